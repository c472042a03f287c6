"""The cross-method validation suite behind `graindamp validate` (validation/validate.py is
its entry point).

  figures.py    a figure with its tolerance, a case's result, the input error
  runner.py     runs graindamp and the Ritz reference, several at once, with a progress line
  common.py     reading the runs' files, the settings as --set arguments
  plate.py      the plate's parameters and mode frequencies, the Ritz reference's
  statistics.py Student's t, the prediction interval, a mean and its scatter
  plots.py      writing a plot, the speed/accuracy Pareto plot and its labels
  report.py     report.md, validation.json, the document (--doc) and the verdict on stderr
  suite.py      reading the case files and running them one after another
  cases/        one module per case kind, registered in cases/__init__.py's KINDS
"""
import matplotlib

# The plots are written to files: the backend without a display, chosen before any module
# of the package imports pyplot.
matplotlib.use("Agg")
