"""The statistics of the ensembles and arrangements: Student's t quantile (no SciPy here),
the prediction interval's factor, a mean with its relative scatter."""
import math


def student_t_quantile(p, dof):
    """The p-quantile of Student's t with `dof` degrees of freedom (p > 0.5): the density
    integrated by Simpson's rule from 0, the bound found by bisection."""
    c = math.exp(math.lgamma((dof + 1) / 2) - math.lgamma(dof / 2)) / math.sqrt(dof * math.pi)
    density = lambda t: c * (1 + t * t / dof) ** (-(dof + 1) / 2)  # noqa: E731

    def cdf(x, n=2000):
        h = x / n
        s = density(0) + density(x) + sum((4 if i % 2 else 2) * density(i * h) for i in range(1, n))
        return 0.5 + s * h / 3

    low, high = 0.0, 1.0
    while cdf(high) < p:
        high *= 2
    for _ in range(60):
        mid = 0.5 * (low + high)
        low, high = (mid, high) if cdf(mid) < p else (low, mid)
    return 0.5 * (low + high)


def prediction_factor(members, coverage):
    """How many of an ensemble's standard deviations from its mean one more arrangement may
    lie at the given two-sided coverage: Student's prediction interval, t_{n-1} sqrt(1 + 1/n).
    With a handful of members their standard deviation is itself uncertain (3 members: its
    estimate is below half the true one 1 time in 9), which 3 sd alone would not allow for."""
    return student_t_quantile(0.5 + coverage / 2, members - 1) * math.sqrt(1 + 1 / members)


def mean_and_scatter(values):
    """The mean of a run's members, and their relative standard deviation (0 for one)."""
    mean = sum(values) / len(values)
    if len(values) < 2:
        return mean, 0.0
    variance = sum((v - mean) ** 2 for v in values) / (len(values) - 1)
    return mean, math.sqrt(variance) / abs(mean)
