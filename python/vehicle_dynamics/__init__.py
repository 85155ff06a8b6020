"""Vehicle models declared with the ``model!`` DSL, natively in Python.

``hmmwv()``, ``hmmwv("coupled")``, ``hmmwv("mf")``, ``hmmwv("damper-table")`` and
``bicycle()`` give the built-in models (:func:`read_tir` reads a Magic Formula tire
property file into ``hmmwv("mf")``'s parameters);
``load("libmy_vehicle.so")`` loads any model from the C library that
``model_capi::export!`` builds. Every model is a :class:`Model`: parameters by name
(checked against the model's own table), ``rhs``, ``jacobian_x``, ``jacobian_u``,
``outputs``, ``equilibrium``, ``linearize``, ``simulate`` and ``simulate_batch``.
The HMMWV's manoeuvres of ``hmmwv run`` are :func:`manoeuvre` and
:func:`manoeuvre_batch`.
"""

from ._native import (
    DivergedError,
    Model,
    builtin,
    load,
    manoeuvre,
    manoeuvre_batch,
    read_tir,
)

__all__ = [
    "DivergedError",
    "Model",
    "bicycle",
    "hmmwv",
    "load",
    "manoeuvre",
    "manoeuvre_batch",
    "read_tir",
]


HMMWV_FORMS = ("published", "coupled", "mf", "damper-table")


def hmmwv(form: str = "published") -> Model:
    """The 14-DOF HMMWV: ``"published"`` (the published form), ``"coupled"`` (the
    consistent derivation), ``"mf"`` (the published form with the Magic Formula tire;
    its coefficients from a ``.tir`` file with :func:`read_tir` or ``tire="mf:FILE"``)
    or ``"damper-table"`` (the published form with tabulated dampers)."""
    if form not in HMMWV_FORMS:
        raise ValueError(f"form = {form!r} must be one of {', '.join(HMMWV_FORMS)}")
    return builtin(form)


def bicycle() -> Model:
    """The planar single-track (bicycle) model with linear tires."""
    return builtin("bicycle")
