"""The workbench in a real browser (Debian's Chromium, headless, driven by Playwright): the
plots draw the run's own numbers (read back from the SVG the page drew, against the command
line's CSV), hover shows them, re-runs overlay and Clear removes them, a bad value is marked
with the command line's message and changes nothing, the downloads round-trip through
`ballthrow simulate`, a link reproduces the run, the fan repeats with its seed."""

import json
import re
import xml.etree.ElementTree as ET

import numpy as np
import pytest
from chromium import browser, canvas_pixels, pytestmark, server  # noqa: F401 - fixtures, the skip rule
from chromium import open_page as open_any

from ballthrow.cli import main
from ballthrow.web.workbench.links import link

SIZE = {"width": 1400, "height": 950}


def open_page(browser, url):
    url += ("&" if "?" in url else "?") + "quality=low"
    return open_any(browser, url, SIZE, ready="window.workbench && window.workbench.ready", accept_downloads=True)


def runs(page) -> int:
    return page.evaluate("window.workbench.runs().length")


def wait_runs(page, n):
    page.wait_for_function(f"window.workbench.runs().length === {n} && !window.workbench.state.busy", timeout=60_000)


def field(page, key, component=None):
    return page.locator(f'[id="f-{key}{"" if component is None else f"-{component}"}"]')


def cli_csv(capsys, tmp_path, *args) -> dict[str, np.ndarray]:
    out = tmp_path / "cli.csv"
    assert main(["simulate", *args, "--csv", str(out)]) == 0
    capsys.readouterr()
    rows = np.loadtxt(out, delimiter=",", skiprows=1, ndmin=2)
    return dict(zip(("t", "x", "y", "z", "vx", "vy", "vz", "wx", "wy", "wz"), rows.T, strict=True))


def cli_json(capsys, *args) -> dict:
    assert main(["simulate", *args, "--json"]) == 0
    return json.loads(capsys.readouterr().out)


def drawn(page, plot, series):
    """A series as the page drew it: its polyline's pixels mapped back through the plot's data window."""
    g = page.locator(f'figure[data-plot="{plot}"] g.data')
    x0, x1, y0, y1 = map(float, g.get_attribute("data-domain").split())
    left, top, w, h = map(float, g.get_attribute("data-area").split())
    line = g.locator(f'polyline[data-series="{series}"]')
    if line.count() == 0:
        return None, None
    px = np.array([p.split(",") for p in line.get_attribute("points").split()], dtype=float)
    xy = np.column_stack([x0 + (px[:, 0] - left) / w * (x1 - x0), y0 + (1 - (px[:, 1] - top) / h) * (y1 - y0)])
    return xy, (0.006 * (x1 - x0) / w, 0.006 * (y1 - y0) / h)  # half the 0.01 px the points are rounded to


def assert_drawn(page, plot, series, xs, ys):
    xy, (tx, ty) = drawn(page, plot, series)
    assert xy is not None, f"{plot} has no {series}"
    assert len(xy) == len(xs)
    np.testing.assert_allclose(xy[:, 0], xs, rtol=0, atol=tx + 1e-12)
    np.testing.assert_allclose(xy[:, 1], ys, rtol=0, atol=ty + 1e-12)


def count(page, selector):
    return page.locator(selector).count()


def test_opens_on_the_papers_first_run_and_draws_its_numbers(server, browser, capsys, tmp_path):
    page, problems = open_page(browser, server + "/workbench")
    assert page.locator("#preset").input_value() == "paper-fig13"
    want = cli_csv(capsys, tmp_path, "paper-fig13")
    for comp in "xyz":  # r(t), v(t), w(t): every step, as the command line wrote it
        assert_drawn(page, "time-position", f"run-{comp}", want["t"], want[comp])
        assert_drawn(page, "time-velocity", f"run-v{comp}", want["t"], want[f"v{comp}"])
        assert_drawn(page, "time-spin", f"run-w{comp}", want["t"], want[f"w{comp}"])
    for plane in ("y-x", "y-z", "x-z"):
        h, v = plane.split("-")
        assert_drawn(page, f"proj-{plane}", "run", want[h], want[v])
    # equal scales in the projections: a metre is as long across as up
    g = page.locator('figure[data-plot="proj-y-z"] g.data')
    x0, x1, y0, y1 = map(float, g.get_attribute("data-domain").split())
    _, _, w, h = map(float, g.get_attribute("data-area").split())
    assert w / (x1 - x0) == pytest.approx(h / (y1 - y0), rel=1e-9)
    # the numbers shown are the command line's
    js = cli_json(capsys, "paper-fig13")
    cell = page.locator('#numbers td[data-key="final.position"]')
    assert json.loads(cell.get_attribute("data-value")) == js["final"]["position"]
    assert main(["simulate", "paper-fig13"]) == 0
    assert page.locator("#cli-text").text_content() + "\n" == capsys.readouterr().out
    # hover: the values under the pointer, at t = 5 s
    svg = page.locator('figure[data-plot="time-position"] svg')
    box = svg.bounding_box()
    g = page.locator('figure[data-plot="time-position"] g.data')
    x0, x1, _, _ = map(float, g.get_attribute("data-domain").split())
    left, top, w, h = map(float, g.get_attribute("data-area").split())
    page.mouse.move(box["x"] + left + (5.0 - x0) / (x1 - x0) * w, box["y"] + top + h / 2)
    tip = page.locator('figure[data-plot="time-position"] .tip')
    tip.wait_for(state="visible")
    k = int(np.argmin(np.abs(want["t"] - 5.0)))
    text = tip.inner_text()
    assert "t = 5 s" in text
    for comp in "xyz":
        value = float(text.split(f"{comp} = ")[1].split()[0])
        assert value == pytest.approx(want[comp][k], rel=1e-5, abs=1e-9)
    # the animation draws the ball's scene (not a blank canvas) and the scrubber moves the ball
    if page.evaluate("window.workbench.view.playing"):
        page.locator("#play").click()
    page.locator("#scrub").fill("500")
    t = page.evaluate("window.workbench.view.t")
    assert t == pytest.approx(want["t"][-1] / 2, rel=0.01)
    def canvas():  # once the view has drawn the frame the scrubber asked for (it clears `dirty` as it renders)
        page.wait_for_function("window.workbench.view.dirty === false", timeout=120_000)
        return canvas_pixels(page, "view3d")

    def trail_pixels(shot):  # the trail is drawn amber (#ffb020)
        r, g, b = shot[..., 0], shot[..., 1], shot[..., 2]
        return int(((r > 200) & (g > 120) & (g < 215) & (b < 120)).sum())

    half = canvas()
    page.locator("#scrub").fill("1000")
    whole = canvas()
    assert half.std() > 8 and trail_pixels(whole) > trail_pixels(half) > 20  # the trail grows with the ball
    page.locator("#trail").uncheck()
    assert trail_pixels(canvas()) < trail_pixels(whole) / 4  # fig. 12: no trail
    dot = page.locator('figure[data-plot="proj-y-z"] circle.dot')
    assert dot.get_attribute("visibility") == "visible"
    assert problems == []
    page.close()


def test_rerun_overlays_and_clear_removes_them(server, browser, capsys, tmp_path):
    page, problems = open_page(browser, server + "/workbench?preset=paper-fig14")
    field(page, "release.spin", 2).fill("50 rad/s")
    field(page, "release.spin", 2).press("Enter")
    wait_runs(page, 2)
    want = cli_csv(capsys, tmp_path, "paper-fig14", "--set", "release.spin=['0 rad/s', '20 rad/s', '50 rad/s']")
    before = cli_csv(capsys, tmp_path, "paper-fig14")
    for plane in ("y-x", "y-z", "x-z"):
        h, v = plane.split("-")
        assert_drawn(page, f"proj-{plane}", "run", want[h], want[v])
        assert_drawn(page, f"proj-{plane}", "overlay-1", before[h], before[v])  # the first run, faint
    assert count(page, 'figure[data-plot="time-position"] polyline[data-series^="overlay-"]') == 3
    assert count(page, "#runs li") == 2 and "spin" in page.locator("#runs li.current").inner_text()
    page.locator("#run").click()  # a third
    wait_runs(page, 3)
    assert count(page, 'figure[data-plot="proj-y-x"] polyline[data-series^="overlay-"]') == 2
    page.locator("#clear").click()
    page.wait_for_function("window.workbench.runs().length === 1")
    assert count(page, '#results polyline[data-series^="overlay-"]') == 0 and count(page, "#runs li") == 1
    assert_drawn(page, "proj-y-z", "run", want["y"], want["z"])
    # K instead of h: K = 20 steps over t_max = 10 s is h = 0.5 s (the paper's step study)
    page.locator("#k-steps").fill("20")
    assert field(page, "sim.timestep").input_value() == "0.5 s"
    page.locator("#k-steps").press("Enter")
    wait_runs(page, 2)
    assert page.evaluate("window.workbench.current().result.columns.t.length") == 21
    assert problems == []
    page.close()


def test_a_bad_value_is_marked_with_the_command_lines_message_and_changes_nothing(server, browser, capsys):
    page, problems = open_page(browser, server + "/workbench?preset=paper-fig14")
    lines = "[...document.querySelectorAll('#results polyline')].map(p => [p.dataset.series, p.getAttribute('points')])"
    drawn_before = page.evaluate(lines)
    url_before = page.url
    assert main(["simulate", "paper-fig14", "--set", "ball.mass=-5 g"]) == 2
    message = capsys.readouterr().err.removeprefix("ballthrow: error: ").strip()
    field(page, "ball.mass").fill("-5 g")
    field(page, "ball.mass").press("Enter")
    page.wait_for_function("window.workbench.errors.length > 0 && !window.workbench.state.busy")
    box = page.locator('.field[data-key="ball.mass"]')
    assert "invalid" in box.get_attribute("class")
    assert box.locator(".msg").inner_text() == message
    assert page.evaluate("window.workbench.errors.at(-1)") == {"field": "ball.mass", "error": message, "status": 400}
    assert runs(page) == 1 and page.url == url_before
    # two of the page's own frames: anything the refused run could have drawn would be drawn by now
    page.evaluate("new Promise(done => requestAnimationFrame(() => requestAnimationFrame(done)))")
    assert page.evaluate(lines) == drawn_before and page.locator("#numbers").inner_text() != ""
    assert page.evaluate("document.activeElement.id") == "f-ball.mass"
    field(page, "ball.mass").fill("100 g")  # fixed: the mark goes, and it runs
    field(page, "ball.mass").press("Enter")
    wait_runs(page, 2)
    assert "invalid" not in box.get_attribute("class")
    assert [p for p in problems if "status of 400" not in p] == []  # the browser logs the refused request
    page.close()


def test_downloads_round_trip_through_ballthrow_simulate(server, browser, capsys, tmp_path):
    page, problems = open_page(browser, server + "/workbench?preset=paper-fig14")
    field(page, "model.magnus").fill("3 g/rad")
    field(page, "sim.seed").fill("11")
    page.locator("#run").click()
    wait_runs(page, 2)
    with page.expect_download() as d:
        page.locator("#dl-toml").click()
    toml = tmp_path / d.value.suggested_filename
    d.value.save_as(toml)
    assert toml.name == "paper-fig14.toml"
    summary = page.evaluate("window.workbench.current().result.summary")
    assert cli_json(capsys, str(toml)) == summary
    with page.expect_download() as d:
        page.locator("#dl-csv").click()
    got = tmp_path / "page.csv"
    d.value.save_as(got)
    assert main(["simulate", str(toml), "--csv", str(tmp_path / "cli.csv")]) == 0
    assert got.read_bytes() == (tmp_path / "cli.csv").read_bytes()
    # each plot as PNG and as SVG
    from PIL import Image

    with page.expect_download() as d:
        page.locator('figure[data-plot="proj-y-z"] button[data-act="png"]').click()
    png = Image.open(d.value.path())
    assert png.format == "PNG" and png.size[0] > 600 and np.asarray(png.convert("L")).std() > 10
    with page.expect_download() as d:
        page.locator('figure[data-plot="time-velocity"] button[data-act="svg"]').click()
    assert d.value.suggested_filename == "paper-fig14-time-velocity.svg"
    root = ET.parse(d.value.path()).getroot()
    series = {e.get("data-series") for e in root.iter("{http://www.w3.org/2000/svg}polyline")}
    assert {"run-vx", "run-vy", "run-vz", "overlay-1-vx"} <= series
    assert "paper-fig14" in root.find("{http://www.w3.org/2000/svg}title").text
    # a pitch file opened in the page runs as it is
    page.locator("#toml-file").set_input_files(str(toml))
    page.wait_for_function("window.workbench.runs().length === 1 && !window.workbench.state.busy")
    assert page.evaluate("window.workbench.current().result.summary") == summary
    # the link reproduces the run
    other, problems2 = open_page(browser, page.url)
    assert other.evaluate("window.workbench.current().result.summary") == summary
    assert other.evaluate("window.workbench.form.texts()") == page.evaluate("window.workbench.current().texts")
    assert problems == [] and problems2 == []
    other.close()
    page.close()


def test_the_command_lines_link_opens_its_pitch(server, browser, capsys):
    overrides = ["release.spin_rate=2000 rpm", "model.temperature=95 degF"]
    page, problems = open_page(browser, server + link("four-seam", overrides))
    want = cli_json(capsys, "four-seam", *[a for o in overrides for a in ("--set", o)])
    assert page.evaluate("window.workbench.current().result.summary") == want
    call = page.locator('#verdict .call[data-judge="umpire"]')
    assert call.inner_text().startswith(f"umpire: {want['call'].upper()}")
    # a call is styled as a call, not as an error (red is the refused field's colour)
    r, g, b = (int(x) for x in re.findall(r"\d+", call.evaluate("e => getComputedStyle(e).color"))[:3])
    assert not (r > g + 60 and r > b + 60), f"the call is drawn red: rgb({r}, {g}, {b})"
    ivb = page.locator('#numbers td[data-key="movement.induced_vertical_break_in"]')
    assert json.loads(ivb.get_attribute("data-value")) == want["movement"]["induced_vertical_break_in"]
    assert ivb.inner_text() == f"{want['movement']['induced_vertical_break_in']:+.1f} in"
    assert count(page, 'figure[data-plot="proj-y-x"] [data-label="mound"]') >= 1  # the field, from the MJCF
    assert problems == []
    page.close()


def test_the_fan_repeats_with_its_seed_and_changes_with_a_new_one(server, browser):
    page, problems = open_page(browser, server + "/workbench?preset=paper-fig16&ensemble=4")
    fan = lambda: page.evaluate("window.workbench.current().result.ensemble.members.map(m => m.end)")  # noqa: E731
    first = fan()
    assert len(first) == 4 and count(page, 'figure[data-plot="proj-y-z"] polyline[data-series^="fan-"]') == 4
    assert count(page, 'figure[data-plot="proj-y-z"] polyline[data-series="noiseless"]') == 1
    assert "4 realisations" in page.locator("#fan-stats").inner_text()
    page.locator("#again").click()
    wait_runs(page, 2)
    assert fan() == first
    page.locator("#newseed").click()
    wait_runs(page, 3)
    assert field(page, "sim.seed").input_value() != "0" and fan() != first
    page.locator("#ens-n").fill("51")
    page.locator("#run").click()
    page.wait_for_function("window.workbench.errors.length > 0 && !window.workbench.state.busy")
    assert page.evaluate("window.workbench.errors.at(-1).field") == "ensemble" and runs(page) == 3
    assert "invalid" in page.locator("#ens-n").get_attribute("class")
    assert [p for p in problems if "status of 400" not in p] == []
    page.close()
