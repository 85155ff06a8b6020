"""Type stubs of the compiled module ``vehicle_dynamics._native``."""

from os import PathLike
from typing import Any, Mapping, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

ArrayLike = Union[npt.ArrayLike, Sequence[float]]
Inputs = Mapping[str, Union[float, ArrayLike]]
StateLike = Union[ArrayLike, Mapping[str, float]]
Path = Union[str, "PathLike[str]"]

class DivergedError(RuntimeError):
    """A run stopped early (non-finite state or a divergence test)."""

    t: float
    """Time of the stop, s."""
    state: npt.NDArray[np.float64]
    """The state then."""
    run: Optional[int]
    """Index of the run in a batch (None for a single run)."""
    columns: Any
    """Manoeuvres only: the columns recorded up to the stop."""

class Model:
    """A vehicle model (built in or loaded from a C library)."""

    @property
    def name(self) -> str: ...
    @property
    def nx(self) -> int: ...
    @property
    def nu(self) -> int: ...
    @property
    def ny(self) -> int: ...
    @property
    def state_names(self) -> list[str]: ...
    @property
    def state_units(self) -> list[str]: ...
    @property
    def input_names(self) -> list[str]: ...
    @property
    def input_units(self) -> list[str]: ...
    @property
    def output_names(self) -> list[str]: ...
    @property
    def output_units(self) -> list[str]: ...
    @property
    def param_names(self) -> list[str]: ...
    def param_table(self) -> list[dict[str, Any]]: ...
    def param(self, name: str) -> float: ...
    def params(self) -> dict[str, float]: ...
    def set_param(self, name: str, value: Union[float, str]) -> None: ...
    def set_params(self, values: Mapping[str, Union[float, str]]) -> None: ...
    def load_params(self, path: Path) -> list[str]: ...
    def copy(self) -> "Model": ...
    def rhs(self, x: ArrayLike, u: Optional[ArrayLike] = None, t: float = 0.0) -> npt.NDArray[np.float64]: ...
    def jacobian_x(self, x: ArrayLike, u: Optional[ArrayLike] = None, t: float = 0.0) -> npt.NDArray[np.float64]: ...
    def jacobian_u(self, x: ArrayLike, u: Optional[ArrayLike] = None, t: float = 0.0) -> npt.NDArray[np.float64]: ...
    def jacobian_p(self, x: ArrayLike, u: Optional[ArrayLike] = None, t: float = 0.0) -> npt.NDArray[np.float64]: ...
    def output_jacobian_p(self, x: ArrayLike, u: Optional[ArrayLike] = None, t: float = 0.0) -> npt.NDArray[np.float64]: ...
    def outputs(self, x: ArrayLike, u: Optional[ArrayLike] = None, t: float = 0.0) -> npt.NDArray[np.float64]: ...
    def equilibrium(
        self, u: Optional[ArrayLike] = None, guess: Optional[ArrayLike] = None, tolerance: float = 1e-9
    ) -> npt.NDArray[np.float64]: ...
    def linearize(
        self, x: ArrayLike, u: Optional[ArrayLike] = None, t: float = 0.0
    ) -> dict[str, npt.NDArray[np.float64]]: ...
    def simulate(
        self,
        duration: float,
        dt: Optional[float] = None,
        sample: Optional[float] = None,
        x0: Optional[StateLike] = None,
        inputs: Optional[Inputs] = None,
        time: Optional[ArrayLike] = None,
        max_abs_state: Optional[float] = None,
        frame: Optional[bool] = None,
        integrator: str = "rk4",
    ) -> Any:
        """Columns by name: a pandas DataFrame when pandas is installed (or frame=True),
        else ``dict[str, ndarray]``. ``integrator``: ``"rk4"`` (step ``dt``, 1 ms by
        default), ``"dp54"`` or ``"implicit"`` (built-in models)."""
    def simulate_batch(
        self,
        duration: float,
        dt: Optional[float] = None,
        sample: Optional[float] = None,
        params: Optional[list[Mapping[str, Union[float, str]]]] = None,
        inputs: Optional[Union[Inputs, list[Inputs]]] = None,
        time: Optional[ArrayLike] = None,
        x0: Optional[StateLike] = None,
        max_abs_state: Optional[float] = None,
        threads: Optional[int] = None,
        on_diverged: str = "raise",
        integrator: str = "rk4",
    ) -> dict[str, npt.NDArray[np.float64]]: ...

def builtin(name: str) -> Model: ...
def load(path: Path, prefix: Optional[str] = None) -> Model: ...
RoadMu = Union[float, tuple[float, float], str, "PathLike[str]"]

def manoeuvre(
    model: Model,
    name: str,
    *,
    frame: Optional[bool] = None,
    speed_kmh: Optional[float] = None,
    handwheel_deg: Optional[float] = None,
    steer_file: Optional[Path] = None,
    preview_s: Optional[float] = None,
    prediction_s: Optional[float] = None,
    course_scale: Optional[float] = None,
    duration: Optional[float] = None,
    dt: Optional[float] = None,
    sample: Optional[float] = None,
    integrator: Optional[str] = None,
    speed_control: Optional[str] = None,
    brake_at: Optional[float] = None,
    brake_torque_front: Optional[float] = None,
    brake_torque_rear: Optional[float] = None,
    road_mu: Optional[RoadMu] = None,
    max_sideslip_deg: Optional[float] = None,
    tire: Optional[str] = None,
) -> Any:
    """A manoeuvre of ``hmmwv run`` (``step-steer``, ``double-lane-change``, ``slalom``,
    ``steer-file``, ``iso-lane-change``, ``straight-braking``, ``brake-in-turn``) with
    its options, defaults and ranges (``None``: the manoeuvre's default); the columns of
    the CSV ``hmmwv run`` writes. ``ValueError`` names an option outside its range."""

def manoeuvre_batch(
    model: Model,
    name: str,
    params: list[Mapping[str, Union[float, str]]],
    *,
    threads: Optional[int] = None,
    speed_kmh: Optional[float] = None,
    handwheel_deg: Optional[float] = None,
    steer_file: Optional[Path] = None,
    preview_s: Optional[float] = None,
    prediction_s: Optional[float] = None,
    course_scale: Optional[float] = None,
    duration: Optional[float] = None,
    dt: Optional[float] = None,
    sample: Optional[float] = None,
    integrator: Optional[str] = None,
    speed_control: Optional[str] = None,
    brake_at: Optional[float] = None,
    brake_torque_front: Optional[float] = None,
    brake_torque_rear: Optional[float] = None,
    road_mu: Optional[RoadMu] = None,
    max_sideslip_deg: Optional[float] = None,
    tire: Optional[str] = None,
) -> dict[str, npt.NDArray[np.float64]]: ...
