"""Configuration of the Ratatouille policy network (validated data, no code branches)."""

from __future__ import annotations

from dataclasses import asdict, dataclass, field, fields

from ratatouille.core.bev import BevConfig
from ratatouille.core.state import StateConfig

HEADS = ("hybrid", "continuous", "discrete")
#: How the network sees the crowd: tracked people (Ratatouille, DR-MPC) or the LiDAR's
#: bird's-eye view (the SCAND baseline, docs/scand.md).
ENCODERS = ("tracked", "bev")


@dataclass(frozen=True)
class PolicyConfig:
    """Sizes and action space of :class:`~ratatouille.policy.model.RatatouillePolicy`.

    Parameters
    ----------
    head : {"hybrid", "continuous", "discrete"}
        Action head (see :mod:`ratatouille.policy.heads`).
    horizon : int
        Action chunk length H (steps of ``state.dt``). The discrete head needs H = 1.
    human_embed_dim : int
        Human-avoidance embedding size (paper: 128).
    path_embed_dim : int
        Path-tracking embedding size (Ratatouille: 16; the ablation: 128).
    gru_hidden : int
        GRU hidden size over each history (DR-MPC: 64).
    self_attn_heads, cross_attn_heads : int
        Heads of the human self-attention and the robot->human cross attention.
    fusion_dim : int
        Size of the fused embedding that feeds the head (DR-MPC: 64).
    head_hidden : int
        Hidden width of the head MLP.
    v_max, omega_max : float
        Action limits: v in [0, v_max], omega in [-omega_max, omega_max].
    omega_bins : int
        Hybrid head: equal omega bins (paper: 3, left / straight / right).
    discrete_v_bins, discrete_omega_bins : int
        Discrete head grid (paper: 5 x 5 = 25).
    discrete_weight : float
        Hybrid head: w_d, the weight of the bin-sequence negative log-likelihood.
    state : StateConfig
        Shape of the input state.
    encoder : {"tracked", "bev"}
        The human-avoidance input: the tracked people's histories (GRU + attention), or a small
        CNN over the bird's-eye view of the LiDAR (``bev``).
    bev : BevConfig
        The bird's-eye view (``encoder: bev`` only).
    bev_channels : int
        Width of the BEV CNN's first layer (doubled in the next two).
    """

    head: str = "hybrid"
    horizon: int = 3
    human_embed_dim: int = 128
    path_embed_dim: int = 16
    gru_hidden: int = 64
    self_attn_heads: int = 8
    cross_attn_heads: int = 2
    fusion_dim: int = 64
    head_hidden: int = 256
    v_max: float = 1.0
    omega_max: float = 1.0
    omega_bins: int = 3
    discrete_v_bins: int = 5
    discrete_omega_bins: int = 5
    discrete_weight: float = 1.0
    state: StateConfig = field(default_factory=StateConfig)
    encoder: str = "tracked"
    bev: BevConfig = field(default_factory=BevConfig)
    bev_channels: int = 8

    def __post_init__(self) -> None:
        if self.encoder not in ENCODERS:
            raise ValueError(f"encoder must be one of {ENCODERS}, got {self.encoder!r}")
        if self.bev_channels < 1:
            raise ValueError(f"bev_channels must be >= 1, got {self.bev_channels}")
        if self.head not in HEADS:
            raise ValueError(f"head must be one of {HEADS}, got {self.head!r}")
        if not 1 <= self.horizon <= 8:
            raise ValueError(f"horizon must be in [1, 8], got {self.horizon}")
        if self.head == "discrete" and self.horizon != 1:
            raise ValueError("the discrete head is defined for horizon 1 only (paper: 25 bins, H = 1)")
        if self.gru_hidden % self.self_attn_heads or self.gru_hidden % self.cross_attn_heads:
            raise ValueError("gru_hidden must be divisible by the attention head counts")
        for name in ("human_embed_dim", "path_embed_dim", "fusion_dim", "head_hidden", "omega_bins",
                     "discrete_v_bins", "discrete_omega_bins"):
            if getattr(self, name) < 1:
                raise ValueError(f"{name} must be >= 1")
        if self.v_max <= 0 or self.omega_max <= 0 or self.discrete_weight <= 0:
            raise ValueError("v_max, omega_max and discrete_weight must be positive")
        if self.head == "hybrid" and self.omega_bins ** self.horizon > 4096:
            raise ValueError("omega_bins ** horizon is too large for the hybrid head")

    def to_dict(self) -> dict:
        return asdict(self)

    @classmethod
    def from_dict(cls, d: dict) -> "PolicyConfig":
        known = {f.name for f in fields(cls)}
        unknown = set(d) - known
        if unknown:
            raise ValueError(f"unknown policy config keys: {sorted(unknown)}")
        d = dict(d)
        if isinstance(d.get("state"), dict):
            d["state"] = StateConfig(**d["state"])
        if isinstance(d.get("bev"), dict):
            d["bev"] = BevConfig(**d["bev"])
        return cls(**d)
