# Type stubs of the eigenhand package (written by hand; tests/python/test_stubs.py
# checks that they name exactly the package's public names). Units: SI.
import os
from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

_PathLike = Union[str, os.PathLike]
_FloatArray = npt.NDArray[np.float64]
_IntArray = npt.NDArray[np.int32]
# An object mesh: a file (OBJ, PLY, OFF, STL) or (vertices (n,3) float64, faces (m,3) int).
_MeshArg = Union[_PathLike, Tuple[npt.ArrayLike, npt.ArrayLike]]

__all__: List[str]

class InputError(ValueError):
    file: str
    line: int
    reason: str

class Design:
    name: str
    design_file: str
    urdf_file: str
    dofs: int
    joint_names: List[str]
    link_names: List[str]
    actuator_names: List[str]
    actuator_forces: _FloatArray
    joint_limits: _FloatArray
    parameters: Dict[str, float]
    free_parameters: Dict[str, float]
    length_scale: float
    stable_tolerance: float
    grasp_force: float
    warnings: List[str]

class Pool:
    file: str
    design_name: str
    friction_edges: int
    warnings: List[str]
    ids: List[str]
    objects: List[str]
    postures: _FloatArray
    object_origins: _FloatArray
    contact_offsets: _IntArray
    contact_links: List[str]
    contact_positions: _FloatArray
    contact_normals: _FloatArray
    contact_friction: _FloatArray
    contact_torsion: _FloatArray
    contact_models: List[str]
    def __len__(self) -> int: ...
    @staticmethod
    def from_arrays(design: Design, joints: Union[npt.ArrayLike, Mapping[str, npt.ArrayLike]],
                    contact_offsets: npt.ArrayLike, links: Sequence[Union[str, int]], positions: npt.ArrayLike,
                    normals: npt.ArrayLike, friction: Union[float, npt.ArrayLike],
                    model: Union[None, str, Sequence[str]] = None, torsion: Union[float, npt.ArrayLike] = 0.0,
                    ids: Optional[Sequence[str]] = None, objects: Optional[Sequence[str]] = None,
                    object_origins: Optional[npt.ArrayLike] = None, friction_edges: int = 8) -> Pool: ...

class AnalysisResult:
    ids: List[str]
    status: List[str]
    status_code: _IntArray
    unbalanced: _FloatArray
    total_normal_force: _FloatArray
    joint_residual: _FloatArray
    normal_forces: _FloatArray
    contact_offsets: _IntArray
    tendon_forces: _FloatArray
    joint_torques: _FloatArray
    object_wrench: _FloatArray
    iterations: _IntArray
    backend: List[str]
    counts: Dict[str, int]
    def normal_forces_of(self, grasp: int) -> _FloatArray: ...
    def __len__(self) -> int: ...
    def to_json(self) -> str: ...
    def to_csv(self) -> str: ...
    def to_dict(self) -> Dict[str, Any]: ...

class QualityResult:
    ids: List[str]
    epsilon: _FloatArray
    volume: _FloatArray
    facets: _IntArray
    status: List[str]
    status_code: _IntArray
    threshold: float
    counts: Dict[str, int]
    at_least_threshold: int
    def __len__(self) -> int: ...
    def to_json(self) -> str: ...
    def to_csv(self) -> str: ...
    def to_dict(self) -> Dict[str, Any]: ...

class SoftFingerResult:
    status: str
    ok: bool
    message: str
    r_major: float
    r_minor: float
    a: float
    b: float
    approach: float
    peak_pressure: float
    effective_modulus: float
    torsion_thesis: float
    torsion_exact: float
    torsion: float
    def to_dict(self) -> Dict[str, Any]: ...

class OptimizeResult:
    status: str
    solved: bool
    message: str
    free_parameters: Dict[str, float]
    parameters: Dict[str, float]
    baseline: Dict[str, float]
    objective: Optional[float]
    counts: Dict[str, Dict[str, Optional[Dict[str, int]]]]
    ids: List[str]
    weight: _FloatArray
    baseline_residual: _FloatArray
    optimized_residual: _FloatArray
    warnings: List[str]
    def verdicts(self, design: str, mode: str) -> List[str]: ...
    def to_params_yaml(self) -> str: ...
    def to_json(self) -> str: ...
    def to_per_grasp_csv(self) -> str: ...
    def to_dict(self) -> Dict[str, Any]: ...

class Closing:
    outcome: str
    message: str
    posture: _FloatArray
    contact_links: List[str]
    contact_positions: _FloatArray
    contact_normals: _FloatArray
    actuation: float
    max_unbalance: float
    final_unbalance: float
    epsilon: float
    advance: float
    steps: int
    object_pose: _FloatArray
    object_origin: _FloatArray
    def to_dict(self) -> Dict[str, Any]: ...

class CandidatesResult:
    object: str
    outcome: List[str]
    contacts: _IntArray
    max_unbalance: _FloatArray
    final_unbalance: _FloatArray
    epsilon: _FloatArray
    actuation: _FloatArray
    advance: _FloatArray
    stiffness: _FloatArray
    touched: int
    stable: int
    def ranking(self, by: str = "epsilon") -> List[int]: ...
    def __len__(self) -> int: ...
    def __getitem__(self, index: int) -> Closing: ...
    def to_pool(self) -> Pool: ...
    def to_dict(self) -> Dict[str, Any]: ...

# (axes (6, n), semi_axes (n,)) of a manipulability ellipsoid.
_Ellipsoid = Tuple[_FloatArray, _FloatArray]

class StiffnessResult:
    ids: List[str]
    status: List[str]
    analysed: List[bool]
    rho: _FloatArray
    K: _FloatArray
    compliance: _FloatArray
    eigenvalues: _FloatArray
    eigenvectors: _FloatArray
    rank: _IntArray
    hand_rank: _IntArray
    min_eigenvalue: _FloatArray
    asymmetry: _FloatArray
    slip_plus: _FloatArray
    slip_minus: _FloatArray
    slip: _FloatArray
    internal_dimension: _IntArray
    internal_forces: List[Optional[_FloatArray]]
    rigid_body_motions: List[Optional[_FloatArray]]
    motion_per_input: List[Optional[_FloatArray]]
    wrench_per_input: List[Optional[_FloatArray]]
    force_per_input: List[Optional[_FloatArray]]
    kinematic_manipulability: List[Optional[_Ellipsoid]]
    force_manipulability: List[Optional[_Ellipsoid]]
    contact_stiffness: List[Optional[_FloatArray]]
    def __len__(self) -> int: ...
    def to_json(self) -> str: ...
    def to_csv(self) -> str: ...
    def to_table(self) -> str: ...
    def to_dict(self) -> Dict[str, Any]: ...

class SweepResult:
    table: Dict[str, Any]
    parameters: List[str]
    average: _FloatArray
    best: int
    failed: int
    def to_csv(self) -> str: ...
    def to_json(self) -> str: ...
    def to_dict(self) -> Dict[str, Any]: ...

class PlanResult:
    form_closed: int
    annealing_status: str
    quality: _FloatArray
    epsilon: _FloatArray
    outcome: List[str]
    pregrasps: _FloatArray
    anneal_seconds: float
    closing_seconds: float
    def __len__(self) -> int: ...
    def to_pool(self) -> Pool: ...
    def to_dict(self) -> Dict[str, Any]: ...

class MjcfExport:
    xml: str
    files: Dict[str, str]
    dof_joints: List[str]
    actuator_motors: List[List[str]]
    actuator_forces: List[float]
    start_q: _FloatArray
    has_object: bool
    object_mass: float
    object_pieces: int
    contact_model: str
    def to_dict(self) -> Dict[str, Any]: ...

def load_design(path: _PathLike, overrides: Mapping[str, float] = ..., package_path: Sequence[str] = ...) -> Design: ...
def load_pool(path: _PathLike, design: Design, geometry_check: bool = True) -> Pool: ...
def analyze(design: Design, pool: Pool, tendon_force: Optional[float] = None, backend: str = "active_set",
            threads: Optional[int] = None) -> AnalysisResult: ...
def quality(design: Design, pool: Pool, threshold: float = 0.05) -> QualityResult: ...
def stiffness(design: Design, pool: Pool, contact_stiffness: Optional[float] = None, contact_model_stiffness: bool = False,
              tangential_ratio: float = 1.0, tendon: str = "constant", tendon_stiffness: Optional[float] = None,
              tendon_force: Optional[float] = None, geometric_terms: bool = True, grasp: Optional[str] = None,
              threads: Optional[int] = None) -> StiffnessResult: ...
def soft_finger(model: str, load: float, friction: float, finger_radii: Tuple[float, float],
                object_radii: Tuple[float, float], angle: float = 0.0, depth: Optional[float] = None,
                modulus: Optional[float] = None, finger_modulus: Optional[float] = None,
                finger_poisson: Optional[float] = None, object_modulus: Optional[float] = None,
                object_poisson: Optional[float] = None, formula: str = "thesis") -> SoftFingerResult: ...
def optimize(spec: Union[_PathLike, Mapping[str, Any]], *, threads: Optional[int] = None, backend: Optional[str] = None,
             objective: Optional[str] = None, transpose: Optional[bool] = None, strict: Optional[bool] = None,
             geometry_check: Optional[bool] = None, package_path: Sequence[str] = (),
             base_dir: Optional[_PathLike] = None) -> OptimizeResult: ...
def simulate(design: Design, mesh: _MeshArg, position: npt.ArrayLike = ..., rpy: npt.ArrayLike = ...,
             closing: Mapping[str, Any] = ..., allow_open: bool = False, scale: float = 1.0) -> Closing: ...
def candidates(design: Design, mesh: _MeshArg, count: int = 400, threads: Optional[int] = None, margin: float = 0.01,
               approach: Optional[npt.ArrayLike] = None, closing_axis: Optional[npt.ArrayLike] = None,
               closing: Mapping[str, Any] = ..., allow_open: bool = False, scale: float = 1.0,
               name: str = "object") -> CandidatesResult: ...
def sweep(spec: _PathLike, threads: Optional[int] = None, allow_open: bool = False,
          package_path: Sequence[str] = ...) -> SweepResult: ...
def plan(design: Design, mesh: _MeshArg, eigengrasps: Optional[_PathLike] = None, iterations: int = 20000, best: int = 20,
         seed: int = 1, closing: Mapping[str, Any] = ..., threads: Optional[int] = None, allow_open: bool = False,
         scale: float = 1.0, name: str = "object") -> PlanResult: ...
def export_mjcf(design: Design, path: Optional[_PathLike] = None, mesh: Optional[_MeshArg] = None,
                position: npt.ArrayLike = ..., rpy: npt.ArrayLike = ..., density: float = 500.0, friction: float = 0.5,
                contact_model: str = "", torsion: float = 0.001, gravity: npt.ArrayLike = ...,
                allow_open: bool = False, scale: float = 1.0) -> MjcfExport: ...
