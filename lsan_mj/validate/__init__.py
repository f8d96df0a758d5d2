"""Validating the laws against contact physics (issue 7): stalls (`stall`), the sweep
runner every sweep command shares (`sweep`), the break-away sweep (`friction_sweep`) and
the validation matrix (`matrix`)."""
