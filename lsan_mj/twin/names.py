"""Element names of the twin's model (the scheme is in `lsan_mj.twin.model.build`)."""

from __future__ import annotations


def name(*parts) -> str:
    """``name("tip", 1, 2) == "tip_1_2"``: the model's element names join their parts."""
    return "_".join(str(p) for p in parts)
