"""How many inputs the property-based tests generate: every one of them under CI, a share of
them on a contributor's machine.

Profiles (the environment chooses one; each is deterministic, ``derandomize=True`` in every test):

* ``full``: each test generates its full count (the number in the test, e.g. 4000 hostile math
  texts).  Chosen when ``CI`` is ``true``, ``1`` or ``yes`` (``.ci/run`` calls ``CI=true make
  test``) or ``DSM_EXAMPLES=full``.
* ``quick`` (otherwise): each test generates :data:`QUICK_SHARE` (a fifth) of its full count,
  at least :data:`QUICK_FLOOR` (or the full count when that is smaller).  Every listed hostile
  case of a test still runs in both profiles; only the number of generated inputs changes.

``DSM_EXAMPLES=quick`` forces the quick profile under CI as well.
"""

from __future__ import annotations

import os

#: the share of the full count a ``quick`` run generates, and its floor
QUICK_SHARE = 0.2
QUICK_FLOOR = 20


def profile() -> str:
    """``"full"`` or ``"quick"``, from ``DSM_EXAMPLES`` or else ``CI`` (see the module docstring)."""
    chosen = os.environ.get("DSM_EXAMPLES", "").strip().lower()
    if chosen in ("full", "quick"):
        return chosen
    if chosen:
        raise ValueError(f"DSM_EXAMPLES={chosen!r}: expected 'full' or 'quick'")
    return "full" if os.environ.get("CI", "").strip().lower() in {"1", "true", "yes"} else "quick"


def examples(full: int, floor: int = QUICK_FLOOR) -> int:
    """The number of inputs a test whose full count is ``full`` generates in this profile.

    ``floor``: the fewest a quick run takes (a loop of whole random cases, each as strong as any
    other, may name a lower one than a Hypothesis test, whose first inputs are its simplest).
    """
    if profile() == "full":
        return full
    return min(full, max(floor, round(full * QUICK_SHARE)))
