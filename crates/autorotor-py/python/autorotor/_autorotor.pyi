"""Type stubs of the compiled module (crates/autorotor-py/src/lib.rs)."""

from typing import Any, List, Optional, Sequence, Tuple

import numpy as np
import numpy.typing as npt

class ConfigError(ValueError): ...
class SimulationError(RuntimeError): ...
class UnsolvedError(RuntimeError): ...

_Overrides = Sequence[Tuple[str, Any]]

def resolve(name: str, text: str, base_dir: str, overrides: _Overrides, purpose: str) -> str: ...
def simulate(
    name: str, text: str, base_dir: str, overrides: _Overrides
) -> Tuple[
    List[str],
    List[npt.NDArray[np.float64]],
    List[npt.NDArray[np.float64]],
    str,
    Optional[str],
]: ...
def safety(
    name: str, text: str, base_dir: str, overrides: _Overrides
) -> Tuple[str, Optional[str]]: ...
def trim(
    name: str,
    text: str,
    base_dir: str,
    overrides: _Overrides,
    rpm: Optional[float] = None,
    lift_n: Optional[float] = None,
    load_factor: Optional[float] = None,
    solve_for: Optional[str] = None,
    lo: Optional[float] = None,
    hi: Optional[float] = None,
) -> str: ...
def torque_curve(
    name: str, text: str, base_dir: str, overrides: _Overrides
) -> Tuple[
    List[str],
    List[npt.NDArray[np.float64]],
    npt.NDArray[np.bool_],
    List[str],
    str,
]: ...
def hump(name: str, text: str, base_dir: str, overrides: _Overrides) -> str: ...
def min_shaft_angle(
    name: str,
    text: str,
    base_dir: str,
    overrides: _Overrides,
    lo_deg: float,
    hi_deg: float,
    criterion: str,
) -> str: ...
def sweep(
    name: str,
    text: str,
    base_dir: str,
    analysis: str,
    axes: Sequence[Tuple[str, Sequence[float]]],
    jobs: Optional[int] = None,
    shard: Optional[Tuple[int, int]] = None,
) -> List[Tuple[str, str]]: ...
def merge(parts: Sequence[Tuple[str, str]]) -> List[Tuple[str, str]]: ...
def presets() -> List[str]: ...
def airfoils() -> List[str]: ...
def polar(
    name: str, surface: str, alpha_deg: List[float], reynolds: float
) -> Tuple[np.ndarray, np.ndarray]: ...
def channels(blades: int) -> List[str]: ...
def version() -> str: ...
def read_config(path: str) -> str: ...
