"""What the suite writes: validation.json and report.md into the output folder, the
document (--doc DIR: DIR/validation.md with its plots in DIR/validation/), and the verdict
on stderr."""
import datetime
import glob
import json
import os
import shutil
import sys

from .suite import other_mode

DOC_PLOTS = "validation"  # the document's plots: in this folder beside it


def describe(key):
    """What a figure without a note of its own is, from its name."""
    for ending, text in (("balance_error", "the energy balance's residual, relative to its largest term"),
                         ("db_rms", "the accelerance's dB RMS difference from the reference over the band"),
                         ("mode_error", "the worst relative error of the modes against the reference"),
                         ("frequency_error", "the worst relative frequency error against the reference"),
                         ("unmatched_peaks", "reference peaks without a peak within 2 % in the run")):
        if key.endswith(ending):
            return text
    return ""


def all_hold(results):
    return all(f.holds for r in results for f in r.figures.values())


def write_results_json(output, mode, results, wall_s, skipped):
    """validation.json: every figure under its case, with the run's verdict."""
    data = {"mode": mode, "holds": all_hold(results), "wall_time_s": wall_s,
            "not_run_in_this_mode": list(skipped),
            "cases": {r.name: {"title": r.title, "wall_time_s": r.wall_s,
                               "holds": all(f.holds for f in r.figures.values()),
                               "figures": {k: f.json() for k, f in r.figures.items()}}
                      for r in results}}
    with open(os.path.join(output, "validation.json"), "w") as f:
        json.dump(data, f, indent=1)


def summary_lines(mode, results, wall_s, skipped):
    """The report's opening: the verdict, the cases left to the other mode, the table of
    every figure."""
    lines = [f"{sum(len(r.figures) for r in results)} figures in {len(results)} cases, "
             f"{'all hold' if all_hold(results) else 'NOT ALL HOLD'}; {wall_s:.0f} s.", "",
             "Dimensionless figures (relative errors, fractions) are given in percent.", ""]
    if skipped:
        lines += [f"Left to `--{other_mode(mode)}` (not run in this mode): "
                  + ", ".join(f"`{n}`" for n in skipped) + ".", ""]
    lines += ["| case | figure | value | tolerance | holds | what it is |", "|---|---|---|---|---|---|"]
    for r in results:
        for key, f in r.figures.items():
            bound = "≤" if f.sense == "max" else "≥"
            lines.append(f"| {r.name} | {key} | {f.shown(f.value)} | {bound} {f.shown(f.tolerance)} "
                         f"| {'yes' if f.holds else '**no**'} | {f.note or describe(key)} |")
    return lines


def case_lines(results, plot_folder):
    """Each case's section: its description, tables and plots (linked in plot_folder, a
    path relative to the report; "" for beside it)."""
    lines = []
    for r in results:
        lines += ["", f"## {r.name}: {r.title}", "", r.description, "",
                  f"Wall time {r.wall_s:.0f} s.", ""]
        lines += [s + "\n" for s in r.sections if s]
        lines += [f"![{p}]({os.path.join(plot_folder, p)})\n" for p in r.plots]
    return lines


def write_report(output, mode, results, wall_s, skipped=()):
    """validation.json and report.md into output; returns whether every figure holds."""
    write_results_json(output, mode, results, wall_s, skipped)
    lines = ([f"# graindamp validate ({mode})", ""] + summary_lines(mode, results, wall_s, skipped)
             + case_lines(results, ""))
    with open(os.path.join(output, "report.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    return all_hold(results)


def doc_header(folder, mode, results, only):
    """The document's line on where it comes from: the command that writes it, and this
    one's run (written into folder): its mode, its cases and the date."""
    chosen = f" --only {' '.join(only)}" if only else ""
    command = f"graindamp validate --{mode}{chosen} --doc {folder}"
    names = ", ".join(f"`{r.name}`" for r in results)
    return (f"*This file is written by `graindamp validate --doc doc` in the source folder, not by "
            f"hand. This one: `{command}` on {datetime.date.today().isoformat()}, the {mode} mode, "
            f"{len(results)} case{'' if len(results) == 1 else 's'} ({names}).*")


def write_doc(folder, output, mode, results, wall_s, skipped, only):
    """folder/validation.md: the report with doc_header under its title, its plots copied from
    the output folder into folder/validation/ (emptied of the plots of the document before).
    Returns the document's path."""
    plots = os.path.join(folder, DOC_PLOTS)
    os.makedirs(plots, exist_ok=True)
    for old in glob.glob(os.path.join(plots, "*.png")):
        os.remove(old)
    for r in results:
        for p in r.plots:
            shutil.copy(os.path.join(output, p), os.path.join(plots, p))
    lines = ([f"# graindamp validate ({mode})", "", doc_header(folder, mode, results, only), ""]
             + summary_lines(mode, results, wall_s, skipped) + case_lines(results, DOC_PLOTS))
    path = os.path.join(folder, "validation.md")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    return path


def print_verdict(output, mode, results, wall_s):
    """Each failing figure with its margin, then the count of those that hold, on stderr."""
    if sys.stderr.isatty():
        sys.stderr.write("\n")
    for r in results:
        for key, f in r.figures.items():
            if not f.holds:
                print(f"graindamp: validation: case {r.name}: {key} = {f.value:.4g} {f.unit} does not "
                      f"hold ({'≤' if f.sense == 'max' else '≥'} {f.tolerance:g}): {f.margin()}"
                      + (f"; {f.note}" if f.note else ""), file=sys.stderr)
    count = sum(len(r.figures) for r in results)
    failed = sum(not f.holds for r in results for f in r.figures.values())
    print(f"graindamp: validation ({mode}): {count - failed} of {count} figures hold in "
          f"{len(results)} cases, {wall_s:.0f} s; report in {os.path.join(output, 'report.md')}",
          file=sys.stderr)
