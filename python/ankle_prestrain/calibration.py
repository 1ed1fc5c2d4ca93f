"""calibrate(): `ankle calibrate` from Python (docs/calibration.md)."""
import json
import os

from . import _core
from .model import Model


def calibrate(model, curves, fit="slack", free_offset=False, max_iterations=60):
    """Fits `model`'s parameters to measured curves, as `ankle calibrate` does.

    curves: a CSV file or a list of them (moment_Nm and dtheta_deg, for a free joint also
    inversion_deg, internal_rotation_deg; optionally sd_deg or weight; for a model of the
    general statics its sweep and response, e.g. force_N and displacement_mm, optionally
    sd_mm or sd_deg or weight: xml/README.md's calibration section). fit: the `--fit` list
    ("slack", "slack,A", "ATF.slack", ...). free_offset: each curve's zero is fitted.
    Returns (fitted Model, record): the record is calibration.json's content as a dict.
    A bad curve raises InputError (`FILE:LINE: what is wrong`); a bad argument ValueError
    or TypeError naming it.
    """
    if not isinstance(model, Model):
        raise TypeError(f"calibrate(): model must be an ankle_prestrain.Model, not {type(model).__name__}")
    if isinstance(curves, (str, os.PathLike)):
        curves = [curves]
    try:
        paths = [os.fspath(c) for c in curves]
    except TypeError:
        raise TypeError("calibrate(): curves must be a path or a list of paths") from None
    if not paths:
        raise ValueError("calibrate(): curves: at least one curve is needed")
    if len(set(paths)) != len(paths):
        raise ValueError("calibrate(): curves: a curve is given twice")
    if not isinstance(fit, str):
        raise TypeError(f"calibrate(): fit must be a str, not {type(fit).__name__}")
    if isinstance(max_iterations, bool) or not isinstance(max_iterations, int):
        raise TypeError(f"calibrate(): max_iterations must be an int, not {type(max_iterations).__name__}")
    if not 1 <= max_iterations <= 10000:
        raise ValueError(f"calibrate(): max_iterations must be in [1, 10000] (got {max_iterations})")
    try:
        core, record = _core.calibrate(model._core, paths, fit, bool(free_offset), max_iterations)
    except ValueError as e:
        if isinstance(e, _core.InputError):
            raise
        raise ValueError(f"calibrate(): {e}") from None
    return Model(core), json.loads(record)
