"""The report in a real browser: headless Chromium loads it offline, without console messages,
with the math rendered as MathML and every figure decoded."""

import shutil
import sys

import pytest

from dsm_symbolic.outputs import report as R
from dsm_symbolic.outputs.browser import find_chromium, load_page
from dsm_symbolic.outputs.figures import region_map_figure, write_all
from _samples import sample_results
from dsm_symbolic.outputs.source import entries_from_results


def _chromium():
    exe = find_chromium()
    if exe is None:
        msg = "SKIPPED LOUDLY: Chromium is not installed (apt-get install chromium); the report was not loaded"
        sys.stderr.write(msg + "\n")
        pytest.skip(msg)
    return exe


def _region_map():
    boxes = [(-50.0, -25.0, 0.0, 0.5, "true"), (-25.0, 0.0, 0.0, 0.5, "false"),
             (-50.0, -25.0, 0.5, 1.0, "undecided"), (-25.0, 0.0, 0.5, 1.0, "true")]
    return {"maps": {"sigma_lower": {"boxes": boxes, "areas": {}}}, "source": "test boxes"}


@pytest.fixture(scope="module")
def loaded(tmp_path_factory):
    exe = _chromium()
    d = tmp_path_factory.mktemp("report")
    figs = write_all(d / "figures", formats=("png", "svg"),
                     figures={"fig:remark2_region_map": (_region_map, region_map_figure, lambda data: {},
                                                         "Region map")})
    entries = entries_from_results(sample_results(extra=True))
    html_path, _ = R.write(entries, d / "report.html", figures=figs, source="sample")
    return load_page(html_path, exe=exe), entries, figs


def test_the_report_loads_without_any_console_message(loaded):
    page, _, _ = loaded
    assert page.returncode == 0
    assert page.console == []
    assert page.status is not None, "the page's self-check did not run"
    assert page.status["errors"] == []


def test_the_math_is_rendered_as_mathml_with_a_size(loaded):
    page, entries, _ = loaded
    st = page.status
    assert st["mathml_namespace"] is True
    assert st["math"] >= len([e for e in entries if e.derived is not None])
    assert st["math_sized"] == st["math"], "every <math> element has a nonzero box"
    assert st["math_nodes"] > st["math"]


def test_every_figure_is_present_and_decoded(loaded):
    page, _, figs = loaded
    assert page.status["images"] == len(figs)
    assert page.status["images_decoded"] == len(figs)


def test_the_filter_script_leaves_all_claims_shown_at_first(loaded):
    page, entries, _ = loaded
    assert f'<span id="shown-count">{len(entries)}</span>' in page.dom
