"""The one assembly of a plant's continuous ``control.StateSpace`` from its matrices.

Every linear plant module returns its model as the matrices of ``ẋ = A x + B u + L r``,
``y = C x + D_u u + D_r r`` (``u`` the actuator forces, N; ``r`` the road inputs); the plant
modules and the env definitions (whose controlled plant may drop a passive damper) make the
model from them here, with the named states, inputs and outputs controllers read.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    import control


def state_space(matrices: Mapping[str, np.ndarray], states: Sequence[str],
                inputs: Sequence[str], outputs: Sequence[str], name: str) -> control.StateSpace:
    """``control.ss`` of ``matrices`` (``A``, ``B``, ``L``, ``C``, ``D_u``, ``D_r``) with inputs
    ``[u, r]`` in that order, named ``inputs``."""
    import control

    m = matrices
    return control.ss(m["A"], np.hstack([m["B"], m["L"]]), m["C"],
                      np.hstack([m["D_u"], m["D_r"]]), states=list(states), inputs=list(inputs),
                      outputs=list(outputs), name=name)
