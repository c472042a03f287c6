"""The case kinds: a case file's "kind" names the function that runs it, each
kind(runner, name, spec, mode, folder, result), which runs the case's runs into folder and
adds its figures, tables and plots to result."""
from .accelerance import accelerance_case
from .claims import claims_case
from .coupled import coupled_case
from .lammps_bed import lammps_bed_case
from .modes import modes_case
from .promise import promise_case
from .resting_sphere import resting_sphere_case
from .solid_plate import solid_plate_case
from .trade import trade_case

KINDS = {"modes": modes_case, "accelerance": accelerance_case, "coupled": coupled_case,
         "trade": trade_case, "claims": claims_case, "resting_sphere": resting_sphere_case,
         "promise": promise_case, "lammps_bed": lammps_bed_case, "solid_plate": solid_plate_case}
