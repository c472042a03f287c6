"""What a case measures: its figures (a value with its tolerance), its tables and plots."""
import math


class InputProblem(Exception):
    """Bad input to the suite: exit status 2."""


class Figure:
    """A value with its tolerance. sense 'max': value <= tolerance holds; 'min': >=."""

    def __init__(self, value, tolerance, unit="", sense="max", note=""):
        self.value, self.tolerance, self.unit, self.sense, self.note = (
            value, tolerance, unit, sense, note)

    @property
    def holds(self):
        if self.value is None or not math.isfinite(self.value):
            return False
        return self.value <= self.tolerance if self.sense == "max" else self.value >= self.tolerance

    def margin(self):
        """How far beyond the tolerance a failing value is, as text."""
        if self.value is None or not math.isfinite(self.value):
            return "no finite value"
        excess = self.value - self.tolerance if self.sense == "max" else self.tolerance - self.value
        ratio = abs(self.value / self.tolerance) if self.tolerance else float("inf")
        return f"{excess:.3g} {self.unit} beyond (value/tolerance = {ratio:.3g})".replace("  ", " ")

    def shown(self, number):
        """A value or tolerance as the report gives it: a dimensionless figure (a relative error,
        a fraction) in percent, everything else in its unit."""
        if self.unit:
            return f"{number:.4g} {self.unit}"
        return f"{100 * number:.4g} %"

    def json(self):
        return {"value": self.value, "tolerance": self.tolerance, "holds": self.holds,
                "unit": self.unit, "bound": "at most" if self.sense == "max" else "at least",
                **({"note": self.note} if self.note else {})}


class CaseResult:
    """One case's figures (key -> Figure), its report sections (markdown) and its plots
    (file names in the output folder)."""

    def __init__(self, name, spec):
        self.name, self.title = name, spec.get("title", name)
        self.description = spec.get("description", "")
        self.figures, self.sections, self.plots = {}, [], []
        self.wall_s = 0.0

    def add(self, key, figure):
        self.figures[key] = figure

    def table(self, heading, header, rows):
        lines = [f"**{heading}**", "", "| " + " | ".join(header) + " |",
                 "|" + "---|" * len(header)]
        lines += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
        self.sections.append("\n".join(lines))
