"""A paper's claims, checked on our numbers: each a comparison of two rows' values.

A table spec lists them under ``claims``::

    claims:
    - claim: IDRL's arrival rate is at least 16% above DDPG's
      metric: arrival
      a: 'U(1, 2) m: IDRL'                 # row names of the same spec
      b: 'U(1, 2) m: DDPG, targets assigned at random'
      holds_if: a >= 1.16 * b              # or a <= K * b, a >= K (no b), a better than b,
                                           #    a not better than b
      stat: value                          # or std: the spread over test episodes, or
                                           #    training_std: the spread of the training
                                           #    episode reward, second half of training
                                           #    (a pooled row: the mean over its rows)

``a better than b``: a's 95% interval lies wholly on the better side of b's (the metric
says which side is better); ``a not better than b``: it does not.
"""

import re

from experiments.metrics import lookup

RATIO = re.compile(r"^a\s*(>=|<=)\s*(?:([-+0-9.eE]+)\s*\*\s*)?b$")
CONSTANT = re.compile(r"^a\s*(>=|<=)\s*([-+0-9.eE]+)$")
ORDER = re.compile(r"^a (not )?better than b$")


def check_claim(claim: dict, rows: list[str]) -> None:
    """ValueError naming the claim if it is malformed or names unknown rows."""
    test = claim.get("holds_if", "")
    if not (RATIO.match(test) or CONSTANT.match(test) or ORDER.match(test)):
        raise ValueError(f"claim {claim.get('claim')!r}: cannot read holds_if {test!r}")
    needs_b = not CONSTANT.match(test)
    for key in ("a", "b") if needs_b else ("a",):
        if claim.get(key) not in rows:
            raise ValueError(f"claim {claim.get('claim')!r}: {key}={claim.get(key)!r} is no row")
    if claim.get("stat", "value") not in ("value", "std", "training_std"):
        raise ValueError(f"claim {claim.get('claim')!r}: stat must be value, std or training_std")
    if claim.get("stat", "value") != "value" and ORDER.match(test):
        raise ValueError(
            f"claim {claim.get('claim')!r}: 'better than' compares intervals of values"
        )


def evaluate_claim(claim: dict, summaries: dict[str, dict], env_id: str) -> tuple[str, bool]:
    """``(our numbers in words, whether the claim holds)``; ``summaries`` maps row -> summary."""
    stat, test = claim.get("stat", "value"), claim["holds_if"]
    metric = lookup(env_id, claim["metric"])
    a = summaries[claim["a"]]
    if m := CONSTANT.match(test):
        op, k = m.group(1), float(m.group(2))
        holds = a[stat] >= k if op == ">=" else a[stat] <= k
        return f"a = {a[stat]:.4g}", holds
    b = summaries[claim["b"]]
    if m := RATIO.match(test):
        op, k = m.group(1), float(m.group(2) or 1.0)
        holds = a[stat] >= k * b[stat] if op == ">=" else a[stat] <= k * b[stat]
        ratio = f", a / b = {a[stat] / b[stat]:.3g}" if b[stat] else ""
        return f"a = {a[stat]:.4g}, b = {b[stat]:.4g}{ratio}", holds
    negated = ORDER.match(test).group(1) is not None
    higher = metric.higher_is_better
    better = a["ci_low"] > b["ci_high"] if higher else a["ci_high"] < b["ci_low"]
    words = (
        f"a = {a['value']:.4g} [{a['ci_low']:.4g}, {a['ci_high']:.4g}], "
        f"b = {b['value']:.4g} [{b['ci_low']:.4g}, {b['ci_high']:.4g}]"
    )
    return words, (not better) if negated else better
