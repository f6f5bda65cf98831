"""Small dense linear algebra inside Numba (no allocation beyond the caller's arrays).

The systems here are tiny (at most 10-12 unknowns), so plain Gaussian elimination
with partial pivoting and a Cholesky test are faster than calling LAPACK.
"""
from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True)
def solve_inplace(A, b):
    """Solve A y = b by Gaussian elimination with partial pivoting; A and b are
    overwritten (b holds y on return). Returns False when A is singular to working
    precision."""
    m = b.shape[0]
    for c in range(m):
        p = c
        big = abs(A[c, c])
        for r in range(c + 1, m):
            if abs(A[r, c]) > big:
                big = abs(A[r, c])
                p = r
        if big == 0.0 or not np.isfinite(big):
            return False
        if p != c:
            for k in range(m):
                tmp = A[c, k]
                A[c, k] = A[p, k]
                A[p, k] = tmp
            tmp = b[c]
            b[c] = b[p]
            b[p] = tmp
        inv = 1.0 / A[c, c]
        for r in range(c + 1, m):
            f = A[r, c] * inv
            if f != 0.0:
                for k in range(c, m):
                    A[r, k] -= f * A[c, k]
                b[r] -= f * b[c]
    for c in range(m - 1, -1, -1):
        s = b[c]
        for k in range(c + 1, m):
            s -= A[c, k] * b[k]
        b[c] = s / A[c, c]
    return True


@njit(cache=True)
def det_small(A, work):
    """Determinant of a small square matrix (A is copied into work, shape >= A)."""
    m = A.shape[0]
    for i in range(m):
        for j in range(m):
            work[i, j] = A[i, j]
    d = 1.0
    for c in range(m):
        p = c
        big = abs(work[c, c])
        for r in range(c + 1, m):
            if abs(work[r, c]) > big:
                big = abs(work[r, c])
                p = r
        if big == 0.0:
            return 0.0
        if p != c:
            d = -d
            for k in range(m):
                tmp = work[c, k]
                work[c, k] = work[p, k]
                work[p, k] = tmp
        d *= work[c, c]
        for r in range(c + 1, m):
            f = work[r, c] / work[c, c]
            for k in range(c, m):
                work[r, k] -= f * work[c, k]
    return d


@njit(cache=True)
def is_positive_definite(A, work):
    """True when the symmetric matrix A is positive definite (Cholesky succeeds)."""
    m = A.shape[0]
    for i in range(m):
        for j in range(i + 1):
            s = A[i, j]
            for k in range(j):
                s -= work[i, k] * work[j, k]
            if i == j:
                if not s > 0.0:
                    return False
                work[i, i] = np.sqrt(s)
            else:
                work[i, j] = s / work[j, j]
    return True
