"""Products over a batch of rows that round every row alike, whatever the batch size.

BLAS evaluates a one-row product with a different kernel (gemv) than a many-row one (gemm), and
the two round differently, so a single environment would drift from the same environment inside
a batch. :func:`batched_rows_product` therefore never hands BLAS a single row.
"""

from __future__ import annotations

import numpy as np

Array = np.ndarray


def batched_rows_product(z: Array, M: Array) -> Array:
    """``z @ M.T`` for a batch ``z`` of shape (N, c), with the same rounding for every N.

    ``M`` is one matrix (r, c) shared by the rows, or one per row (N, r, c) — domain
    randomisation — evaluated by ``einsum``'s own loops, which round every row alike too.
    """
    if M.ndim == 3:
        return np.einsum("nc,nrc->nr", z, M)
    if z.shape[0] == 1:
        return (np.concatenate([z, z]) @ M.T)[:1]
    return z @ M.T
