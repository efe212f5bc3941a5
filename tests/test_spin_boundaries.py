"""The reductions of an outcome map along the spin, against hand-made maps, a brute-force loop and monotone maps."""
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from ttlib.inversion_map import (
    OUTCOMES, RUN_FIELDS, SlidingOutcomes, count_between, lift_off_boundary, lowest_spin, runs_below_lift_off,
    spins_with,
)

INV, LIFT, NOT, SING = (OUTCOMES.index(k) for k in ("inverted", "lift-off", "not inverted", "singular"))


def grid_of(code, spins=None, mus=None, **fields):
    """A SlidingOutcomes map with the given codes (P, Q); other per-run fields nan unless given."""
    code = np.asarray(code, dtype=np.int8)
    p, q = code.shape
    spins = np.arange(1.0, p + 1.0) * 10.0 if spins is None else np.asarray(spins, dtype=float)
    mus = np.geomspace(0.1, 1.0, q) if mus is None else np.asarray(mus, dtype=float)
    w, mu = np.meshgrid(spins, mus, indexing="ij")
    nan = np.full(code.shape, np.nan)
    per_run = {name: fields.get(name, nan) for name in RUN_FIELDS if name not in ("omega3", "mu", "outcome")}
    return SlidingOutcomes(omega3=w, mu=mu, outcome=code, **per_run, friction="viscous", eps=0.0,
                           theta0=0.1, t_end=8.0)


def brute_force(code, spins):
    """Each column read by a plain loop from the lowest spin up."""
    lowest = {k: [] for k in range(len(OUTCOMES))}
    contact, lift, above = [], [], []
    for j in range(code.shape[1]):
        for k in lowest:
            found = [spins[i] for i in range(code.shape[0]) if code[i, j] == k]
            lowest[k].append(found[0] if found else np.nan)
        first = None
        for i in range(code.shape[0]):
            if code[i, j] == LIFT:
                first = i
                break
        lift.append(spins[first] if first is not None else np.nan)
        contact.append(spins[first - 1] if first is not None and first > 0 else np.nan)
        above.append(first is not None and all(code[i, j] == LIFT for i in range(first, code.shape[0])))
    return lowest, np.array(contact), np.array(lift), np.array(above)


def test_hand_made_map():
    # spins 10..60; columns: a clean boundary at 50, lift-off already at 10, no lift-off,
    # lift-off at 30 with an inverting run above it at 50
    code = [[NOT, LIFT, NOT, NOT],
            [NOT, LIFT, NOT, INV],
            [INV, LIFT, INV, LIFT],
            [INV, LIFT, INV, LIFT],
            [LIFT, LIFT, SING, INV],
            [LIFT, LIFT, INV, LIFT]]
    gmin = np.linspace(0.0, 1.0, 24).reshape(6, 4)
    grid = grid_of(code, mus=[0.1, 0.2, 0.5, 1.0], min_normal_force=gmin)
    b = lift_off_boundary(grid)
    np.testing.assert_array_equal(b.mu, [0.1, 0.2, 0.5, 1.0])
    np.testing.assert_array_equal(b.contact, [40.0, np.nan, np.nan, 20.0])
    np.testing.assert_array_equal(b.lift_off, [50.0, 10.0, np.nan, 30.0])
    np.testing.assert_array_equal(b.lifts_above, [True, True, False, False])
    np.testing.assert_array_equal(b.bracketed, [True, False, False, True])
    np.testing.assert_array_equal(b.midpoint(), [45.0, np.nan, np.nan, 25.0])
    np.testing.assert_array_equal(lowest_spin(grid), [30.0, np.nan, 30.0, 20.0])
    np.testing.assert_array_equal(lowest_spin(grid, "singular"), [np.nan, np.nan, 50.0, np.nan])
    np.testing.assert_array_equal(spins_with(grid), [20.0, 30.0, 40.0, 50.0, 60.0])
    np.testing.assert_array_equal(spins_with(grid, "singular"), [50.0])
    assert count_between(grid, 15.0, 45.0) == 5
    assert count_between(grid, 20.0, 30.0) == 0          # open range: neither end counts
    assert count_between(grid, -np.inf, np.inf, "lift-off") == 2 + 6 + 0 + 3
    below = runs_below_lift_off(grid)
    np.testing.assert_array_equal(below.omega3, [40.0, 20.0])
    np.testing.assert_array_equal(below.mu, [0.1, 1.0])
    np.testing.assert_array_equal(below.min_normal_force, [gmin[3, 0], gmin[1, 3]])
    assert not np.any(below.outcome == LIFT)


codes = st.integers(0, len(OUTCOMES) - 1)


@st.composite
def maps(draw):
    p, q = draw(st.integers(1, 7)), draw(st.integers(1, 5))
    code = np.array(draw(st.lists(st.lists(codes, min_size=q, max_size=q), min_size=p, max_size=p)))
    steps = draw(st.lists(st.floats(0.5, 50.0), min_size=p, max_size=p))
    spins = draw(st.floats(-100.0, 100.0)) + np.cumsum(steps)
    return code, spins


@settings(max_examples=200, deadline=None)
@given(maps())
def test_against_a_brute_force_loop(data):
    code, spins = data
    grid = grid_of(code, spins)
    lowest, contact, lift, above = brute_force(code, spins)
    for k, name in enumerate(OUTCOMES):
        np.testing.assert_array_equal(lowest_spin(grid, name), lowest[k])
        expected = [w for i, w in enumerate(spins) if any(code[i, j] == k for j in range(code.shape[1]))]
        np.testing.assert_array_equal(spins_with(grid, name), expected)
    b = lift_off_boundary(grid)
    np.testing.assert_array_equal(b.contact, contact)
    np.testing.assert_array_equal(b.lift_off, lift)
    np.testing.assert_array_equal(b.lifts_above, above)
    lo, hi = spins[0] - 1.0, spins[-1] / 2 + spins[0] / 2
    assert count_between(grid, lo, hi, "inverted") == sum(
        code[i, j] == INV for i in range(code.shape[0]) for j in range(code.shape[1]) if lo < spins[i] < hi)


@st.composite
def monotone_maps(draw):
    """Columns 'not inverted' below row a, 'inverted' from a, 'lift-off' from b >= a (a, b may be P: none)."""
    p, q = draw(st.integers(1, 8)), draw(st.integers(1, 4))
    a = np.array(draw(st.lists(st.integers(0, p), min_size=q, max_size=q)))
    b = np.array([draw(st.integers(int(ai), p)) for ai in a])
    rows = np.arange(p)[:, None]
    code = np.where(rows < a, NOT, np.where(rows < b, INV, LIFT))
    spins = np.cumsum(draw(st.lists(st.floats(1.0, 30.0), min_size=p, max_size=p)))
    return code, spins, a, b


@settings(max_examples=200, deadline=None)
@given(monotone_maps())
def test_monotone_maps_have_their_thresholds(data):
    code, spins, a, b = data
    p = spins.size
    grid = grid_of(code, spins)
    bracket = lift_off_boundary(grid)
    ext = np.r_[spins, np.nan]                       # row p: none
    np.testing.assert_array_equal(bracket.lift_off, ext[b])
    np.testing.assert_array_equal(bracket.contact, np.where((b > 0) & (b < p), ext[b - 1], np.nan))
    np.testing.assert_array_equal(bracket.lifts_above, b < p)
    np.testing.assert_array_equal(lowest_spin(grid), np.where(a < b, ext[a], np.nan))
    ok = bracket.bracketed
    assert np.all(bracket.lift_off[ok] > bracket.midpoint()[ok])
    assert np.all(bracket.midpoint()[ok] > bracket.contact[ok])
    # the contact end is one grid step below the lift-off end
    below = runs_below_lift_off(grid)
    assert below.outcome.shape == (int(ok.sum()),) and not np.any(below.outcome == LIFT)


def test_indexing_and_reshaping_the_record():
    code = np.arange(6).reshape(3, 2) % 4
    grid = grid_of(code, t_half=np.arange(6.0).reshape(3, 2))
    flat = grid.reshape(6)
    assert flat.outcome.tolist() == code.ravel().tolist() and flat.t_end == grid.t_end
    back = flat.reshape(3, 2)
    for name in RUN_FIELDS:
        np.testing.assert_array_equal(getattr(back, name), getattr(grid, name))
    col = grid[:, 1]
    assert col.omega3.tolist() == [10.0, 20.0, 30.0] and col.t_half.tolist() == [1.0, 3.0, 5.0]
    assert col.friction == "viscous" and col.theta0 == 0.1
    with pytest.raises(ValueError, match="reshape"):
        grid.reshape(4)


def _bad(**change):
    grid = grid_of([[NOT, INV], [INV, LIFT]])
    fields = {name: getattr(grid, name) for name in RUN_FIELDS}
    return SlidingOutcomes(**{**fields, **change}, friction="viscous", eps=0.0, theta0=0.1, t_end=8.0)


@pytest.mark.parametrize("outcomes, message", [
    ("not a record", "outcomes must be a SlidingOutcomes record, got str"),
    (grid_of([[NOT, INV]])[0], r"shape \(P, Q\) with P, Q >= 1, got shape \(2,\)"),
    (grid_of(np.zeros((0, 2))), r"P, Q >= 1, got shape \(0, 2\)"),
    (_bad(omega3=np.array([10.0, 20.0])), "must have the shape"),
    (_bad(omega3=np.array([[10.0, 11.0], [20.0, 20.0]])), "omega3 must be constant along each row"),
    (grid_of([[NOT], [INV], [LIFT]], spins=[10.0, 30.0, 20.0]), "omega3 must be strictly increasing"),
    (grid_of([[NOT], [INV]], spins=[10.0, 10.0]), "omega3 must be strictly increasing"),
    (_bad(mu=np.array([[0.1, 1.0], [0.2, 1.0]])), "mu must be constant down each column"),
    (_bad(outcome=np.array([[0, 4], [-1, 1]])), r"codes of OUTCOMES \(0 to 3\), got \[-1, 4\]"),
])
@pytest.mark.parametrize("reduce", [lift_off_boundary, lowest_spin, spins_with, runs_below_lift_off,
                                    lambda g: count_between(g, 0.0, 100.0)])
def test_a_record_that_is_no_map_is_rejected(outcomes, message, reduce):
    with pytest.raises(ValueError, match=message):
        reduce(outcomes)


def test_bad_outcome_names_and_ranges_are_rejected():
    grid = grid_of([[NOT, INV], [INV, LIFT]])
    for call in (lambda: lowest_spin(grid, "lifted"), lambda: spins_with(grid, "Inverted"),
                 lambda: count_between(grid, 0.0, 1.0, "tumbling")):
        with pytest.raises(ValueError, match="outcome must be one of"):
            call()
    for lo, hi in ((5.0, 5.0), (6.0, 5.0), (np.nan, 5.0)):
        with pytest.raises(ValueError, match="low must be less than high"):
            count_between(grid, lo, hi)
