"""The names of the two steady theories, used everywhere a theory is chosen or recorded.

* ``"depth-averaged"``: the depth-averaged μ(I) theory (4.17)–(4.21) with the Bagnold
  reconstruction of §5 (:mod:`chuteflow.steady.depth_averaged`);
* ``"full"``: the full μ(I)-rheology on the cross-section (6.24)–(6.30)
  (:mod:`chuteflow.steady.full_rheology`).

Config keys and table-column prefixes, where a hyphen cannot stand, write the name with an
underscore (:func:`identifier`).
"""

DEPTH_AVERAGED = "depth-averaged"
"""The depth-averaged theory (§4–5)."""
FULL = "full"
"""The full μ(I)-rheology (§6)."""
THEORIES = (DEPTH_AVERAGED, FULL)
"""Every theory, in the order the tables list them."""


def check_theory(name: str) -> str:
    """``name`` if it is one of :data:`THEORIES`, else ``ValueError`` listing them."""
    if name not in THEORIES:
        raise ValueError(f"theory = {name!r} is not one of {list(THEORIES)}")
    return name


def identifier(name: str) -> str:
    """The theory's name as a config key or column prefix: ``depth_averaged`` or ``full``."""
    return check_theory(name).replace("-", "_")
