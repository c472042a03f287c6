"""Reading the runs' files and writing the settings as graindamp's --set arguments."""
import json
import os

# validation/: the case files, paper_claims.py and the extremes matrix are found from it.
VALIDATION_FOLDER = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def settings(overrides):
    """{"Section/Name": value, ...} as --set arguments."""
    args = []
    for key, value in overrides.items():
        args += ["--set", f"{key}={value}"]
    return args


def read_json(path):
    with open(path) as f:
        return json.load(f)


def scene_of(spec):
    """The case's scene file: its path is relative to the case file's folder."""
    return os.path.normpath(os.path.join(spec["_folder"], spec["scene"]))


def read_curve(path, sensor):
    """A run's accelerance.csv at one sensor: the frequencies (Hz, above 0) and levels (dB)."""
    with open(path) as f:
        rows = [line.strip().split(",") for line in f]
    k = rows[0].index(f"{sensor}_dB")
    pairs = [(float(r[0]), float(r[k])) for r in rows[1:] if float(r[0]) > 0]
    return [p[0] for p in pairs], [p[1] for p in pairs]


def run_slug(run_name):
    """A run's name as a folder name: "auto at 0.5 %" -> "auto_at_0.5_pc"."""
    return run_name.replace(" ", "_").replace("%", "pc")
