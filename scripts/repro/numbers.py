"""Mean ± sample std over seeds, as the summary tables print it."""

import math


def mean_std(values):
    """(mean, sample std, n) over the values that are not None."""
    values = [v for v in values if v is not None]
    n = len(values)
    if n == 0:
        return None, None, 0
    m = sum(values) / n
    s = math.sqrt(sum((v - m) ** 2 for v in values) / (n - 1)) if n > 1 else 0.0
    return m, s, n


def ms_text(values, scale=1.0, digits=1):
    m, s, n = mean_std(values)
    if n == 0:
        return "–"
    if n == 1:
        return "%.*f" % (digits, m * scale)
    return "%.*f ± %.*f" % (digits, m * scale, digits, s * scale)
