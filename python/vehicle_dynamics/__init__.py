"""Vehicle models declared with the ``model!`` DSL, natively in Python.

``hmmwv()``, ``hmmwv("coupled")`` and ``bicycle()`` give the built-in models;
``load("libmy_vehicle.so")`` loads any model from the C library that
``model_capi::export!`` builds. Every model is a :class:`Model`: parameters by name
(checked against the model's own table), ``rhs``, ``jacobian_x``, ``jacobian_u``,
``outputs``, ``equilibrium``, ``linearize``, ``simulate`` and ``simulate_batch``.
The HMMWV's manoeuvres of ``hmmwv run`` are :func:`manoeuvre` and
:func:`manoeuvre_batch`.
"""

from ._native import DivergedError, Model, builtin, load, manoeuvre, manoeuvre_batch

__all__ = [
    "DivergedError",
    "Model",
    "bicycle",
    "hmmwv",
    "load",
    "manoeuvre",
    "manoeuvre_batch",
]


def hmmwv(form: str = "published") -> Model:
    """The 14-DOF HMMWV: ``"published"`` (the published form) or ``"coupled"``."""
    if form not in ("published", "coupled"):
        raise ValueError(f"form = {form!r} must be 'published' or 'coupled'")
    return builtin(form)


def bicycle() -> Model:
    """The planar single-track (bicycle) model with linear tires."""
    return builtin("bicycle")
