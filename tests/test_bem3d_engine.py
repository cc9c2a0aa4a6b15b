"""ReflectionEngine: mirror-symmetric meshes solved in a quarter of the matrix memory, with unchanged results.

References, each independent of the engine under test: numpy's dense algebra and Capytaine's own layout of its
block circulant matrices (the block algebra); Capytaine 3.0's own engine on the same symmetric mesh (same matrices,
other linear algebra: round-off only); the plain unfolded mesh (``seaload.drift.hull.plain_body``; the same panels,
so round-off only where Capytaine's integration rules do not switch, see GRID_TIES); tracemalloc (the memory).
"""

import tracemalloc

import numpy as np
import pytest
import capytaine as cpt
from capytaine.tools.block_circulant_matrices import BlockCirculantMatrix, NestedBlockCirculantMatrix

from seaload.bem3d.engine import ReflectionBlocks
from seaload.bem3d.solve import DEFAULT_METHOD, MATRICES_HELD, make_green_function, make_solver, matrix_memory
from seaload.drift.hull import plain_body
from seaload.motions import inertia_matrix, rao
from seaload.papers.a import shallow as sd

#: relative agreement of symmetric and plain meshes (see the module docstring)
ROUND_OFF = 1e-8


@pytest.mark.parametrize("capytaine_matrix", [BlockCirculantMatrix, NestedBlockCirculantMatrix])
def test_reflection_blocks_are_capytaines_layout_and_solve_it(capytaine_matrix):
    # Capytaine's own dense expansion of its 2-block circulant / 4-block nested circulant is the reference layout;
    # numpy's dense solve the reference solution.
    rng = np.random.default_rng(1)
    m = 2 if capytaine_matrix is BlockCirculantMatrix else 4
    blocks = rng.normal(size=(m, 5, 5)) + 1j * rng.normal(size=(m, 5, 5)) + 4 * np.eye(5)
    dense = np.asarray(capytaine_matrix(blocks))
    ours = ReflectionBlocks(blocks)
    np.testing.assert_array_equal(np.asarray(ours), dense)
    x = rng.normal(size=5 * m) + 1j * rng.normal(size=5 * m)
    # 1e-12: a product and an LU solve of a well-conditioned 20 x 20 complex matrix (cond ~ 10)
    np.testing.assert_allclose(ours @ x, dense @ x, rtol=1e-12, atol=1e-12 * np.abs(dense @ x).max())
    np.testing.assert_allclose(ours.lu().solve(x), np.linalg.solve(dense, x), rtol=1e-12,
                               atol=1e-12 * np.abs(np.linalg.solve(dense, x)).max())


def _relative_difference(a, b):
    a, b = np.asarray(a), np.asarray(b)
    return float(np.abs(a - b).max() / np.abs(b).max())


def _solve(body, omega, water_depth=np.inf, solver=None, method=DEFAULT_METHOD):
    """Added mass, damping, excitation of one frequency and two headings, and the RAOs (paper A's mass model)."""
    beta = [np.pi, np.pi / 2]
    problems = [cpt.RadiationProblem(body=body, omega=omega, radiating_dof=d, water_depth=water_depth)
                for d in body.dofs] + [cpt.DiffractionProblem(body=body, omega=omega, wave_direction=b,
                                                              water_depth=water_depth) for b in beta]
    solver = solver or make_solver(method, body=body, water_depth=water_depth)
    ds = cpt.assemble_dataset(solver.solve_all(problems, progress_bar=False), hydrostatics=True)
    return ds


def _compare(a, b, mass_model, tol):
    for var in ("added_mass", "radiation_damping", "diffraction_force", "excitation_force"):
        assert _relative_difference(a[var], b[var]) < tol, var
    m = inertia_matrix(mass_model)
    assert _relative_difference(rao(a, inertia_matrix=m), rao(b, inertia_matrix=m)) < tol


# paper A's hulls at coarse panels: two mirror planes with a lid (F1 box), one plane with a lid (F3, the triangular
# deck), two planes without a lid (F4, the clustered thin barge); one frequency, head and beam seas
CASES = [("F1", 0.2, 5.0, 2, "direct"), pytest.param("F1", 0.2, 5.0, 2, "indirect", marks=pytest.mark.slow),
         pytest.param("F3", 12.0, 0.6, 1, "direct", marks=pytest.mark.slow),
         pytest.param("F4", 0.3, 5.0, 2, "direct", marks=pytest.mark.slow)]


@pytest.mark.filterwarnings("ignore::seaload.bem3d.bodies.ResolutionWarning")   # coarse lids: same in both solves
@pytest.mark.parametrize("figure, panel_size, omega, planes, method", CASES)
def test_engine_gives_capytaines_symmetric_solution(figure, panel_size, omega, planes, method):
    # Same mesh, same matrices: only the storage and the LU (four (n/4)^2 blocks against Capytaine's two (n/2)^2
    # ones) differ, so round-off only: measured <= 2e-15 (ci meshes, 2 frequencies), bound 1e-12.
    case = sd.paper_a_case(figure)
    body = case.full_body(panel_size)
    n = body.mesh_including_lid.nb_faces
    assert matrix_memory(body) == MATRICES_HELD * 16 * n * n / 2 ** planes   # the mirror planes were detected
    stock = cpt.BEMSolver(green_function=make_green_function(body), method=method)
    _compare(_solve(body, omega, method=method), _solve(body, omega, solver=stock), case.mass_model, 1e-12)


def test_symmetric_and_plain_meshes_agree_on_the_clustered_barge():
    # A-F4's cosine-clustered box (two planes, no lid): the plain mesh is the same discretisation, so round-off
    # only (measured 4e-16 at the ci mesh).  Bound ROUND_OFF = 1e-8.
    case = sd.paper_a_case("F4")
    body = case.full_body(0.3)
    _compare(_solve(body, 5.0), _solve(plain_body(body), 5.0), case.mass_model, ROUND_OFF)


#: symmetric against plain on the uniform grids of box_barge / triangular_deck / semi_submersible: measured up to
#: 1.9e-4 (A-F3 damping at the ci mesh), 1e-6 to 1e-5 on the boxes.  Not round-off of the linear algebra: Capytaine
#: integrates the free-surface image of a panel exactly below 7 panel radii and by one point beyond
#: (libDelhommeau Green_Rankine.f90, ``r1 > 7*face_radius``); on a uniform grid many panel pairs sit at exactly 7
#: radii, and the last bit of a reflected panel's centre decides the branch (measured on the A-F1 box at 0.1 m:
#: one entry 1.4e-3 off the brute-force integral with the one-point rule, the quarter mesh's exact one matching it).
#: 1e-3 bounds that discretisation-level difference.
GRID_TIES = 1e-3


@pytest.mark.parametrize("figure, panel_size, omega, water_depth", [
    ("F1", 0.1, 5.0, np.inf), ("F3", 6.0, 0.6, np.inf),
    ("F1", 0.1, 2.0, 0.5)])    # finite depth, k d = 0.36: the workbook's FiniteDepthGreenFunction on the quarter mesh
@pytest.mark.filterwarnings("ignore::seaload.bem3d.bodies.ResolutionWarning")
@pytest.mark.slow
def test_symmetric_and_plain_meshes_agree_on_uniform_grids(figure, panel_size, omega, water_depth):
    case = sd.paper_a_case(figure)
    body = case.full_body(panel_size)
    sym = _solve(body, omega, water_depth)
    _compare(sym, _solve(plain_body(body), omega, water_depth), case.mass_model, GRID_TIES)
    stock = cpt.BEMSolver(green_function=make_green_function(body, water_depth), method=DEFAULT_METHOD)
    _compare(sym, _solve(body, omega, water_depth, solver=stock), case.mass_model, 1e-12)


def test_matrix_memory_is_what_the_engine_stores():
    # S, D and D's LU factors as the engine holds them for one frequency (their numpy bytes) against
    # matrix_memory's estimate: equal (the estimate counts exactly these three), on the two-plane A-F1 box with lid.
    body = sd.paper_a_case("F1").full_body(0.2)
    engine = make_solver(body=body).engine
    mesh = body.mesh_including_lid
    S, D = engine.build_matrices(mesh, mesh, free_surface=0.0, water_depth=np.inf, wavenumber=1.0,
                                 adjoint_double_layer=False, diagonal_term_in_double_layer=True)
    engine.linear_solver(D, np.ones(mesh.nb_faces, complex))
    lu = engine.last_computed_matrices[1]
    held = S.blocks.nbytes + D.blocks.nbytes + sum(f[0].nbytes for f in lu._lu)
    assert held == matrix_memory(body)


@pytest.mark.slow
def test_one_frequency_holds_the_estimated_matrices():
    # The matrices of one frequency, measured by tracemalloc (numpy's allocations: S, D, the LU factors and every
    # temporary), against matrix_memory's estimate, on the two-plane A-F1 hull with lid (512 panels).  Measured:
    # peak / estimate 1.13 (symmetric) and 1.01 (plain); the bound 1.25 leaves room for the Green
    # function's work arrays, and the plain mesh must need at least three times the symmetric one (estimate: four).
    body = sd.paper_a_case("F1").full_body(0.1)
    peaks = []
    for b in (body, plain_body(body)):
        solver = make_solver(body=b)
        problems = [cpt.RadiationProblem(body=b, omega=3.0, radiating_dof=d) for d in b.dofs]
        tracemalloc.start()
        solver.solve_all(problems, progress_bar=False)
        peaks.append(tracemalloc.get_traced_memory()[1])
        tracemalloc.stop()
        assert peaks[-1] < 1.25 * matrix_memory(b)
    assert peaks[1] > 3 * peaks[0]


def test_memory_guard_counts_the_symmetry(monkeypatch):
    # A limit between the quarter-mesh estimate and the plain one: the symmetric body passes the guard that
    # solve_body runs first, its plain twin (four times the matrices) is refused before anything is built.
    from seaload.bem3d import solve_body
    from seaload.bem3d.solve import MAX_MEMORY_ENV, check_memory

    body = sd.paper_a_case("F4").full_body(0.3)
    plain = plain_body(body)
    assert matrix_memory(plain) == 4 * matrix_memory(body)
    monkeypatch.setenv(MAX_MEMORY_ENV, str(2 * matrix_memory(body) / 2**30))
    check_memory(body)
    with pytest.raises(MemoryError, match=f"{plain.mesh.nb_faces} panels need about"):
        solve_body(plain, [5.0])
