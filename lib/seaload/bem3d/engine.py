"""The workbook's Capytaine matrix engine: mirror-symmetric meshes solved in a quarter (or half) of the memory.

Capytaine 3.0 (``capytaine.bem.engines.DefaultMatrixEngine``) builds the
influence matrices of a mesh with m = 2 (one mirror plane) or m = 4 (two
planes, ``ReflectionSymmetricMesh`` nested) mirror images as their first
column of m blocks, ``n x n/m`` entries each.  Two things in its linear
algebra undo most of that saving, measured on paper A's 2784-2792-panel thin
barges (``benchmarks/memory_a_shallow.py``):

* ``NestedBlockCirculantMatrix.to_BlockCirculantMatrix`` is a method under
  ``functools.lru_cache`` (maxsize 128): the cache holds every S and D matrix
  of every frequency, with their re-blocked copies, until 128 of them have
  been made -- 0.19 GiB more per frequency on that barge (measured), 12-15 GB
  over paper A's 60 frequencies (GitHub issue 18 of the workbook);
* a two-plane matrix is re-blocked as a 2 x 2 circulant of (n/2)^2 blocks
  (for S @ x and for the LU), and the LU factorises two (n/2)^2 blocks, copied:
  S, D, their re-blocked copies, the two sums and their factors make 2.5 n^2
  entries, against 3 n^2 for a plain mesh, and n^3/4 of LU work where the
  four (n/4)^2 blocks of the group's block diagonalisation need n^3/16.

:class:`ReflectionEngine` builds the same matrices (same Green function
calls, same entries) and only changes what is stored and how it is solved:
for a matrix of the reflection group Z_2 or Z_2 x Z_2 (block (i, j) = B_{i
xor j}, the layout of Capytaine's ``BlockCirculantMatrix`` with two blocks and
``NestedBlockCirculantMatrix`` with four), the characters chi_k(j) =
(-1)^popcount(k & j) block-diagonalise it,

    M = (1/m) sum_k (chi_k chi_k^T) (x) D_k,   D_k = sum_j chi_k(j) B_j,

so M x = b is solved by b^_k = sum_j chi_k(j) b_j, D_k x^_k = b^_k, x_j =
(1/m) sum_k chi_k(j) x^_k (m LU factorisations of (n/m)^2 blocks, each made
in place), and M x by sum_j B_{i xor j} x_j without ever forming M.  Held at
once per frequency: S, D and the LU factors, 3 n^2 / m complex entries
(:func:`seaload.bem3d.solve.matrix_memory`).  Every other matrix (plain meshes,
rotation symmetries) goes to Capytaine's own code.

References
----------
Ancellin, M. & Dias, F. (2019) Capytaine: a Python-based linear potential flow solver. J. Open Source
Softw. 4(36), 1341 (block circulant matrices of symmetric meshes).
"""

import numpy as np
import scipy.linalg as sl
from capytaine.bem.engines import DefaultMatrixEngine
from capytaine.tools.block_circulant_matrices import BlockCirculantMatrix, NestedBlockCirculantMatrix

__all__ = ["ReflectionEngine", "ReflectionBlocks", "ReflectionLU"]


def characters(m):
    """(m, m) array chi[k, j] = (-1)^popcount(k & j): the characters of Z_2 (m = 2) or Z_2 x Z_2 (m = 4)."""
    if m not in (2, 4):
        raise ValueError(f"a reflection group has 2 or 4 elements here, got {m!r}")
    h2 = np.array([[1.0, 1.0], [1.0, -1.0]])
    return h2 if m == 2 else np.kron(h2, h2)   # kron: chi[k, j] = h2[k >> 1, j >> 1] h2[k & 1, j & 1]


class ReflectionBlocks:
    """A matrix of the reflection group, block (i, j) = ``blocks[i ^ j]``, stored as its first column of blocks.

    Parameters
    ----------
    blocks : ndarray, shape (m, p, p)
        m = 2 or 4 blocks: the interactions of the whole mesh with its first half (quarter).
    """

    def __init__(self, blocks):
        blocks = np.asarray(blocks)
        if blocks.ndim != 3 or blocks.shape[1] != blocks.shape[2]:
            raise ValueError(f"blocks must have the shape (m, p, p), got {blocks.shape}")
        self.blocks = blocks
        self.nb_blocks = m = blocks.shape[0]
        characters(m)   # checks m
        self.shape = (m * blocks.shape[1], m * blocks.shape[2])
        self.ndim = 2
        self.dtype = blocks.dtype

    def __array__(self, dtype=None, copy=True):
        m = self.nb_blocks
        full = np.concatenate([np.concatenate([self.blocks[i ^ j] for j in range(m)], axis=1) for i in range(m)],
                              axis=0)
        return full if dtype is None else full.astype(dtype)

    def __matmul__(self, x):
        if not (isinstance(x, np.ndarray) and x.ndim == 1 and x.shape[0] == self.shape[1]):
            return NotImplemented
        m = self.nb_blocks
        xs = x.reshape(m, -1)
        return np.concatenate([sum(self.blocks[i ^ j] @ xs[j] for j in range(m)) for i in range(m)])

    def matvec(self, x):
        return self @ x

    def lu(self):
        """:class:`ReflectionLU` of this matrix."""
        return ReflectionLU(self)


class ReflectionLU:
    """LU factors of the m diagonal blocks D_k = sum_j chi_k(j) B_j of a :class:`ReflectionBlocks` matrix."""

    def __init__(self, matrix):
        chi = characters(matrix.nb_blocks)
        blocks = matrix.blocks
        self.nb_blocks = matrix.nb_blocks
        self.shape, self.dtype = matrix.shape, matrix.dtype
        self._chi = chi
        self._lu = []
        for k in range(self.nb_blocks):
            d = np.empty(blocks.shape[1:], dtype=blocks.dtype, order="F")   # Fortran order: LAPACK works in place
            np.copyto(d, blocks[0])
            for j in range(1, self.nb_blocks):
                if chi[k, j] > 0:
                    d += blocks[j]
                else:
                    d -= blocks[j]
            self._lu.append(sl.lu_factor(d, overwrite_a=True, check_finite=False))

    def solve(self, b):
        """x with M x = b (b of shape (n,))."""
        m, chi = self.nb_blocks, self._chi
        bs = b.reshape(m, -1)
        xh = [sl.lu_solve(self._lu[k], chi[k] @ bs, check_finite=False) for k in range(m)]
        return (chi.T @ np.asarray(xh) / m).reshape(b.shape)


def _as_reflection_blocks(a):
    """:class:`ReflectionBlocks` view of Capytaine's 2-block circulant or 4-block nested circulant, else ``a``."""
    if (isinstance(a, NestedBlockCirculantMatrix) and a.nb_blocks == 4
            or isinstance(a, BlockCirculantMatrix) and a.nb_blocks == 2) and a.ndim == 2:
        return ReflectionBlocks(np.asarray(a.blocks))
    return a


class ReflectionEngine(DefaultMatrixEngine):
    """Capytaine's ``DefaultMatrixEngine`` with the workbook's storage and LU of mirror-symmetric matrices.

    Same matrices, same Green function; see the module docstring for what is
    stored and why.  Only the ``"lu_decomposition"`` linear solver is changed
    (other solvers and other symmetries: Capytaine's code).
    """

    def __init__(self, *, green_function=None, linear_solver="lu_decomposition"):
        super().__init__(green_function=green_function, linear_solver=linear_solver)
        self.exportable_settings["engine"] = "seaload.bem3d.engine.ReflectionEngine"

    def __str__(self):
        return super().__str__().replace("DefaultMatrixEngine", "ReflectionEngine", 1)

    def _build_matrices_with_symmetries(self, mesh1, mesh2, **gf_params):
        # Capytaine 3.0's lru_cache on this method holds every former matrix (and its copy) alive: let them go.
        NestedBlockCirculantMatrix.to_BlockCirculantMatrix.cache_clear()
        S, K = super()._build_matrices_with_symmetries(mesh1, mesh2, **gf_params)
        return _as_reflection_blocks(S), _as_reflection_blocks(K)

    def linear_solver(self, A, b):
        if self._linear_solver == "lu_decomposition" and isinstance(A, (ReflectionBlocks, ReflectionLU)):
            if isinstance(A, ReflectionBlocks):
                lu = A.lu()
                if self.last_computed_matrices is not None and A is self.last_computed_matrices[1]:
                    # as Capytaine: the factors replace D in the cache (D itself is freed with the caller's reference)
                    self.last_computed_matrices = (self.last_computed_matrices[0], lu)
                A = lu
            return A.solve(b)
        return super().linear_solver(A, b)
