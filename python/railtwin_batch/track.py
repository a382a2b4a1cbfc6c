"""The fastener grid of the FMU's track: index ``i`` (0-based) is the FMU's ``fastener_gamma[i + 1]``."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Dict, List

from . import names


class BadInput(ValueError):
    """Bad user input: the message names what is wrong and the allowed values."""


@dataclass(frozen=True)
class TrackGrid:
    """Fasteners at ``first_fastener_x_m + k * spacing_m`` within ``[x_start_m, x_end_m]``;
    index 0 (``fastener_gamma[1]``) is the first at or after ``x_start_m`` (mirrors
    ``fastener_positions_m`` in ``fmu/src/variables.rs``)."""

    x_start_m: float
    x_end_m: float
    first_fastener_x_m: float
    spacing_m: float

    @classmethod
    def from_start_values(cls, start: Dict[str, float]) -> "TrackGrid":
        return cls(
            x_start_m=start[names.X_START],
            x_end_m=start[names.X_END],
            first_fastener_x_m=start[names.FIRST_FASTENER],
            spacing_m=start[names.SPACING],
        )

    @property
    def _tol(self) -> float:
        return 1e-6 * self.spacing_m

    @property
    def _k0(self) -> int:
        return math.ceil((self.x_start_m - self.first_fastener_x_m - self._tol) / self.spacing_m)

    def positions_m(self) -> List[float]:
        """Positions of every fastener of the rail, m, in FMU index order."""
        out = []
        k = self._k0
        while True:
            x = self.first_fastener_x_m + k * self.spacing_m
            if x > self.x_end_m + self._tol:
                return out
            if x >= self.x_start_m - self._tol:
                out.append(x)
            k += 1

    def index_of(self, x_m: float) -> int:
        """FMU index ``i`` of the fastener at ``x_m``; BadInput if none sits there."""
        k = (x_m - self.first_fastener_x_m) / self.spacing_m
        kr = round(k)
        x_grid = self.first_fastener_x_m + kr * self.spacing_m
        n = len(self.positions_m())
        i = kr - self._k0
        if abs(x_grid - x_m) > self._tol or not (0 <= i < n):
            nearest = min(max(kr, self._k0), self._k0 + n - 1)
            x_near = self.first_fastener_x_m + nearest * self.spacing_m
            raise BadInput(
                f"position {x_m:g} m is not a fastener of the track: fasteners sit at "
                f"{self.first_fastener_x_m} + k * {self.spacing_m} m within "
                f"[{self.x_start_m}, {self.x_end_m}] m (nearest: {x_near:.4f} m)"
            )
        return i
