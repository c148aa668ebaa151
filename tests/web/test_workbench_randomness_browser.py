"""The workbench's Randomness control and its layout, in Debian's Chromium (headless, software
WebGL): a noiseless preset offers the pitcher game's release scatter or the paper's gusts in one
click and runs the fan, labelled as a fan everywhere it is drawn; Same seed repeats it, New seed
changes it, and on a noiseless pitch both say there is nothing random to reseed; at 1280x720 the
animation and the result are on the first screen, no field cuts its value, the legends keep to one
line above their plots. Every wait is on the page's state (a frame takes up to seconds here)."""

import pytest
from chromium import browser, pytestmark, server  # noqa: F401 - fixtures, the skip rule
from chromium import open_page as open_any

from ballthrow.game.difficulty import DIFFICULTIES

HD = {"width": 1280, "height": 720}
FULL_HD = {"width": 1920, "height": 1080}


def open_page(browser, url, size=HD):
    url += ("&" if "?" in url else "?") + "quality=low"
    return open_any(browser, url, size, ready="window.workbench && window.workbench.ready && !window.workbench.state.busy")


def wait_run(page, n):
    """Until the page holds run number n (runs are numbered from 1 on each page) and is idle."""
    page.wait_for_function(f"window.workbench.state.n === {n} && !window.workbench.state.busy", timeout=120_000)


def current(page, path):
    return page.evaluate(f"window.workbench.current().result.{path}")


def fan_labels(page):
    return page.evaluate("[...document.querySelectorAll('.fan-label')].map(e => [e.id || e.closest('.card').id, e.textContent])")


def test_a_noiseless_preset_offers_the_games_release_scatter_and_runs_the_fan(server, browser):
    page, problems = open_page(browser, server + "/workbench?preset=four-seam")
    assert "nothing random" in page.locator("#rand-now").inner_text()
    assert page.locator("#rand-mode").input_value() == "off" and page.locator("#rand-offer").is_hidden()
    page.locator("#ens-on").check()  # a fan of a pitch with nothing random: the offer, at once
    offer = page.locator("#rand-offer")
    offer.wait_for(state="visible")
    assert "nothing random" in offer.inner_text()
    button = offer.locator('[data-offer="scatter"]')
    assert "release scatter 'normal'" in button.inner_text() and "primary" in button.get_attribute("class")
    button.click()  # one click: the game's normal scatter, and the fan runs
    wait_run(page, 2)
    label = "fan of 8, release scatter 'normal', seed 0"
    assert current(page, "ensemble.label") == label and current(page, "ensemble.n") == 8
    # labelled as a fan on both plot cards, over the animation and in the result
    assert sorted(fan_labels(page)) == sorted([["card-time", label], ["card-proj", label], ["fan-note", label], ["result-fan", label]])
    assert page.locator('figure[data-plot="proj-x-z"] polyline[data-series^="fan-"]').count() == 8
    assert page.locator("#fan-note").is_visible() and offer.is_hidden()
    d = DIFFICULTIES["normal"].scatter  # the fields now hold the game's level, as a pitch file would
    si = page.evaluate("window.workbench.state.si")
    assert si["scatter.speed"] == pytest.approx(d.speed) and si["scatter.direction"] == pytest.approx(d.direction)
    assert si["scatter.spin"] == pytest.approx(d.spin)
    assert page.locator("#rand-mode").input_value() == "scatter" and page.locator("#rand-level").input_value() == "normal"
    assert "release scatter 'normal'" in page.locator("#rand-now").inner_text()
    first = current(page, "ensemble.members.map(m => m.end)")
    page.locator("#again").click()
    wait_run(page, 3)
    assert current(page, "ensemble.members.map(m => m.end)") == first
    assert "seed 0 again" in page.locator("#status").inner_text()
    page.locator("#newseed").click()
    wait_run(page, 4)
    seed = page.locator('[id="f-sim.seed"]').input_value()
    assert seed != "0" and page.locator("#rand-seed").inner_text() == seed
    assert current(page, "ensemble.members.map(m => m.end)") != first  # something visible changed: the fan
    assert current(page, "ensemble.label") == f"fan of 8, release scatter 'normal', seed {seed}"
    assert f"new seed {seed}" in page.locator("#status").inner_text()
    # a single run ignores the release scatter: New seed without the fan turns the fan on, where it shows
    page.locator("#ens-on").uncheck()
    page.locator("#newseed").click()
    wait_run(page, 5)
    assert page.locator("#ens-on").is_checked() and current(page, "ensemble.n") == 8
    assert "fan of 8 turned on" in page.locator("#status").inner_text()
    assert [p for p in problems if "status of 400" not in p] == []
    page.close()


def test_a_noiseless_paper_run_has_nothing_to_reseed_and_offers_the_papers_gusts(server, browser):
    page, problems = open_page(browser, server + "/workbench?preset=paper-fig13")
    seed_before = page.locator('[id="f-sim.seed"]').input_value()
    page.locator("#newseed").click()
    offer = page.locator("#rand-offer")
    offer.wait_for(state="visible")
    assert "nothing random to reseed" in page.locator("#status").inner_text()
    assert page.evaluate("window.workbench.state.n") == 1 and page.locator('[id="f-sim.seed"]').input_value() == seed_before
    page.locator("#again").click()  # Same seed runs again, and says why nothing changed
    wait_run(page, 2)
    page.wait_for_function("document.getElementById('status').textContent.includes('nothing random to reseed')")
    assert offer.is_visible() and page.locator("#banner").is_hidden()
    gusts = offer.locator('[data-offer="gusts"]')  # a paper pitch: the paper's gusts come first
    assert "primary" in gusts.get_attribute("class") and "the paper's gusts 'normal'" in gusts.inner_text()
    gusts.click()
    wait_run(page, 3)
    assert current(page, "ensemble.label") == "fan of 8, gusts 'normal' (γ = 0.03 N), seed 0"
    assert page.evaluate("window.workbench.state.si['model.noise']") == pytest.approx(DIFFICULTIES["normal"].gusts)
    assert page.locator("#rand-gamma").input_value() == "0.03" and page.locator("#rand-gamma-unit").inner_text() == "N"
    # the bar's mode: both, at the windy level, written into the fields and run
    page.locator("#rand-level").select_option("windy")
    wait_run(page, 4)
    page.locator("#rand-mode").select_option("both")
    wait_run(page, 5)
    assert current(page, "randomness.text") == "release scatter 'windy' and gusts 'windy' (γ = 0.1 N)"
    assert current(page, "ensemble.label").startswith("fan of 8, release scatter 'windy' and gusts 'windy'")
    errors = page.evaluate("window.workbench.errors.length")
    page.locator("#rand-mode").select_option("off")  # the fan still ticked: nothing random, so the offer, not an error
    page.wait_for_function(f"window.workbench.errors.length > {errors} && !window.workbench.state.busy", timeout=120_000)
    assert page.evaluate("window.workbench.errors.at(-1).field") == "ensemble" and page.evaluate("window.workbench.state.n") == 5
    assert offer.is_visible() and page.locator("#banner").is_hidden()
    assert "invalid" not in (page.locator("#ens-n").get_attribute("class") or "")
    assert "nothing random" in page.locator("#rand-now").inner_text()
    assert [p for p in problems if "status of 400" not in p] == []
    page.close()


LAYOUT = """() => {
  const box = (e) => e.getBoundingClientRect();
  const fields = [...document.querySelectorAll('#params input:not([type=checkbox]), #params textarea, #bar input:not([type=checkbox])')]
    .filter((i) => i.offsetParent)
    .filter((i) => i.scrollWidth > i.clientWidth || (i.tagName === 'TEXTAREA' && i.scrollHeight > i.clientHeight + 2))
    .map((i) => [i.id, i.value, i.scrollWidth, i.clientWidth]);
  const plots = [...document.querySelectorAll('figure.plot')].filter((f) => !f.hidden).map((f) => {
    const cap = box(f.querySelector('figcaption')), svg = box(f.querySelector('svg')), fig = box(f);
    const area = f.querySelector('g.data').getAttribute('data-area').split(' ').map(Number);
    return { plot: f.dataset.plot, caption: cap.height, gap: svg.top - cap.bottom, width: svg.width / fig.width,
             area: area[2] / svg.width, items: f.querySelectorAll('.legend .item').length };
  });
  return { fields, plots, view: box(document.getElementById('view3d')).toJSON(),
           result: box(document.getElementById('card-numbers')).toJSON(),
           verdict: box(document.querySelector('#card-numbers h2')).toJSON(), scrollY: window.scrollY };
}"""


@pytest.mark.parametrize("size", [HD, FULL_HD], ids=["1280x720", "1920x1080"])
def test_the_first_screen_shows_the_animation_and_the_result_and_cuts_no_value(server, browser, size):
    page, problems = open_page(browser, server + "/workbench", size)  # the default preset
    for preset in ("", "four-seam", "wild-wind"):
        if preset:
            n = page.evaluate("window.workbench.state.n")
            page.locator("#preset").select_option(preset)
            wait_run(page, n + 1)
        got = page.evaluate(LAYOUT)
        assert got["fields"] == [], f"{preset or 'default'}: values cut: {got['fields']}"
        h = size["height"]
        assert got["scrollY"] == 0
        assert got["view"]["top"] < h and got["view"]["bottom"] <= h, got["view"]  # the whole canvas
        assert got["result"]["top"] < h and got["verdict"]["bottom"] < h, got["result"]  # the result's head
    page.close()
    assert [p for p in problems if "status of 400" not in p] == []


def test_legends_keep_to_one_line_above_their_plots(server, browser):
    # a fan and earlier runs with long labels: the most a legend holds
    page, problems = open_page(browser, server + "/workbench?preset=paper-fig16&ensemble=6")
    page.locator('[id="f-model.magnus"]').fill("2.5 g/rad")
    page.locator('[id="f-model.magnus"]').press("Enter")
    wait_run(page, 2)
    page.locator('[id="f-release.spin-0"]').fill("25 rad/s")
    page.locator('[id="f-release.spin-0"]').press("Enter")
    wait_run(page, 3)
    got = page.evaluate(LAYOUT)
    assert len(got["plots"]) == 6
    for p in got["plots"]:
        assert p["items"] >= 2, p
        assert p["caption"] < 24, p  # one line: the legend does not wrap
        assert p["gap"] >= 0, p  # and does not cover the plot
        assert p["width"] > 0.97 and p["area"] > 0.75, p  # the plot keeps the card's width, its axes most of it
    assert [p for p in problems if "status of 400" not in p] == []
    page.close()
