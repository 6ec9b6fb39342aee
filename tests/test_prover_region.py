"""Region maps: every box is proved true, proved false, undefined or left open, exactly."""

import json
from fractions import Fraction

import pytest
import sympy as sp

from dsm_symbolic.decision.prover.region import classify_region

x, y = sp.symbols("x y", real=True)
DISC = {x: (-2, 2), y: (-2, 2)}


def _corners(bx):
    return [(a, b) for a in bx[0] for b in bx[1]]


def _nearest_to_origin(bx):
    return tuple(min(max(0, lo), hi) if lo <= 0 <= hi else (lo if abs(lo) < abs(hi) else hi)
                 for lo, hi in bx)


@pytest.fixture(scope="module")
def disc():
    return classify_region(x**2 + y**2 < 1, DISC, depth=12, progress=False, workers=1)


def test_true_boxes_of_the_unit_disc_lie_inside_it(disc):
    assert disc.true_boxes
    for bx in disc.true_boxes:
        # the disc is convex: the box is inside when its corners are
        assert all(a * a + b * b < 1 for a, b in _corners(bx))


def test_false_boxes_of_the_unit_disc_lie_outside_it(disc):
    assert disc.false_boxes
    for bx in disc.false_boxes:
        a, b = _nearest_to_origin(bx)
        assert a * a + b * b >= 1


def test_the_areas_are_exact_fractions_that_add_up_to_the_whole_box(disc):
    total = disc.true_area + disc.false_area + disc.undecided_area + disc.undefined_area
    assert total == 1
    assert isinstance(disc.true_area, Fraction)
    area = sum((bx[0][1] - bx[0][0]) * (bx[1][1] - bx[1][0]) for bx in disc.true_boxes) / 16
    assert area == disc.true_area
    # the disc covers pi/16 of the box
    assert disc.true_area < Fraction(314160, 16 * 100000) < disc.true_area + disc.undecided_area


def test_deeper_maps_leave_less_undecided_area():
    coarse = classify_region(x**2 + y**2 < 1, DISC, depth=8, progress=False, workers=1)
    fine = classify_region(x**2 + y**2 < 1, DISC, depth=12, progress=False, workers=1)
    assert fine.undecided_area < coarse.undecided_area / 2


def test_a_nested_square_root_predicate_is_classified():
    pred = sp.sqrt(1 + sp.sqrt(x**2 + y)) < 2 * x + y
    rm = classify_region(pred, {x: (-2, 2), y: (0, 3)}, depth=12, progress=False, workers=1)
    assert rm.true_area > 0 and rm.false_area > 0
    assert rm.undecided_area < Fraction(1, 10)
    for bx in rm.true_boxes[:50]:
        for a, b in _corners(bx):
            v = sp.sqrt(1 + sp.sqrt(sp.Rational(a) ** 2 + sp.Rational(b))) - 2 * sp.Rational(a) - sp.Rational(b)
            assert v.evalf(30) < 0


def test_boxes_where_the_predicate_has_no_value_are_reported_undefined():
    rm = classify_region(sp.sqrt(x) < 1, {x: (-2, 2)}, depth=8, progress=False, workers=1)
    assert rm.undefined_area > Fraction(4, 10)
    assert all(bx[0][1] <= 0 for bx in rm.undefined_boxes)


def test_the_map_is_json_with_float_areas_and_exact_bounds(disc):
    j = disc.to_json()
    text = json.dumps(j, sort_keys=True)
    back = json.loads(text)
    assert 0 < back["true_area"] < 1
    assert back["areas_exact"]["true"] == str(disc.true_area.numerator) + "/" + str(disc.true_area.denominator)
    assert back["true_boxes"][0][0][0] == str(disc.true_boxes[0][0][0])
    assert back["counts"]["true"] == len(disc.true_boxes)


def test_a_progress_callback_sees_the_fraction_done_rise_to_one():
    seen = []
    classify_region(x < y, {x: (0, 1), y: (0, 1)}, depth=6, workers=1,
                    progress=lambda f, info: seen.append(f))
    assert seen and seen == sorted(seen) and seen[-1] == pytest.approx(1.0)


def test_no_progress_bar_is_drawn_without_a_terminal(capsys):
    classify_region(x < y, {x: (0, 1), y: (0, 1)}, depth=6, workers=1)
    assert capsys.readouterr().err == ""


def test_two_workers_give_the_same_map_as_one():
    one = classify_region(x**2 + y**2 < 1, DISC, depth=10, progress=False, workers=1)
    two = classify_region(x**2 + y**2 < 1, DISC, depth=10, progress=False, workers=2)
    assert (one.true_area, one.false_area, one.undecided_area) == \
        (two.true_area, two.false_area, two.undecided_area)


def test_classify_reports_the_box_of_a_point(disc):
    assert disc.classify({x: 0, y: 0}) == "true"
    assert disc.classify({x: Fraction(19, 10), y: Fraction(19, 10)}) == "false"
    assert disc.classify({x: 5, y: 0}) is None
