"""Mean ± sample std over seeds and the 95 % interval of pooled trials, as the summary
tables print them."""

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


# The two-sided 95 % normal quantile.
Z_95 = 1.959963984540054


def wilson(successes, trials, z=Z_95):
    """Wilson's score interval (low, high) for the rate behind successes of trials: inside
    [0, 1], and not empty at 0 of n or n of n. (0, 1) without trials."""
    if trials < 0 or successes < 0 or successes > trials:
        raise ValueError("%s successes in %s trials" % (successes, trials))
    if trials == 0:
        return 0.0, 1.0
    n, p, z2 = float(trials), successes / float(trials), z * z
    den = 1.0 + z2 / n
    centre = (p + z2 / (2 * n)) / den
    half = z * math.sqrt(p * (1 - p) / n + z2 / (4 * n * n)) / den
    return (0.0 if successes == 0 else max(0.0, centre - half),
            1.0 if successes == trials else min(1.0, centre + half))


def rate_text(values, counts, scale=100.0, digits=1):
    """A success cell: mean ± std of the seeds' rates, then the 95 % interval of their trials
    pooled, e.g. "87.0 ± 3.1 (84.1–89.4)"; counts is (successes, trials)."""
    text = ms_text(values, scale, digits)
    if text == "–" or not counts or not counts[1]:
        return text
    low, high = wilson(*counts)
    return "%s (%.*f–%.*f)" % (text, digits, low * scale, digits, high * scale)


def pooled_counts(results, group):
    """(successes, trials) of group (train or held_out) over every seed of the evaluations'
    results.json contents."""
    k = n = 0
    for res in results:
        for s in (res or {}).get("per_seed", []):
            gk, gn = group_counts(s.get(group))
            k += gk
            n += gn
    return k, n


def group_counts(group):
    """(successes, trials) of one seed's group in results.json ((0, 0) without trials)."""
    trials = int((group or {}).get("trials") or 0)
    if not trials:
        return 0, 0
    # Files of older evaluations may carry only the rate.
    k = int(group["successes"]) if "successes" in group else round(group["success"] * trials)
    return k, trials


def interval_cells(counts):
    """The summary.csv cells after `runs` for a success metric: pooled successes, trials and
    their 95 % interval (none without trials)."""
    low, high = wilson(*counts)
    return [counts[0], counts[1], low, high] if counts[1] else []
