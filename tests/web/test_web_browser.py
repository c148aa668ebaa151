"""The page in a real browser: Debian's Chromium driven by Playwright (headless, SwiftShader's
WebGL2; no browser is ever downloaded). The page loads with no console error, its 3D canvas
is not blank, and a whole round is played with the keyboard alone, the board, score and
statistics on the page matching what the server returned."""

import numpy as np
import pytest
from chromium import browser, canvas_pixels, drawn, pytestmark, server  # noqa: F401 - fixtures, the skip rule
from chromium import open_page as open_any

SIZE = {"width": 800, "height": 560}


def open_page(browser, url):
    return open_any(browser, url, SIZE)


def test_page_loads_clean_and_draws_the_ballpark(server, browser):
    page, problems = open_page(browser, server + "/?quality=low")
    shot = drawn(page)  # the first frame, however long software WebGL takes
    assert shot.std() > 25  # not blank
    # sky above, grass below: the scene is drawn, not just cleared
    top, bottom = shot[: shot.shape[0] // 8].mean(axis=(0, 1)), shot[-shot.shape[0] // 3 :].mean(axis=(0, 1))
    assert top[2] > top[1] and np.abs(top - bottom).sum() > 60
    assert len({tuple(c) for c in (shot[::16, ::16] // 32).reshape(-1, 3)}) > 8
    assert page.locator("#scores tbody tr").count() >= 1 and page.locator("#difficulty input").count() == 3
    assert problems == []
    page.close()


def test_a_full_round_with_the_keyboard_alone(server, browser):
    page, problems = open_page(browser, server + "/?quality=low&tempo=12")
    page.keyboard.type("Keys")
    page.keyboard.press("Enter")
    page.wait_for_function("window.ballthrow.state.game !== null")
    aims = []
    for i in range(12):
        for _ in range(i % 3):
            page.keyboard.press("ArrowLeft")
        page.keyboard.press("ArrowUp" if i % 2 else "ArrowDown")
        aims.append(page.evaluate("[window.ballthrow.state.aim.x, window.ballthrow.state.aim.z]"))
        page.keyboard.press("Space")
        page.wait_for_function(
            f"window.ballthrow.responses.length === {i + 1} && !window.ballthrow.state.busy", timeout=120_000
        )
        if page.evaluate("window.ballthrow.state.finished"):
            break
    responses = page.evaluate("window.ballthrow.responses")
    assert [r["aim"]["x_in"] for r in responses] == pytest.approx([a[0] for a in aims[: len(responses)]])
    assert [r["aim"]["z_in"] for r in responses] == pytest.approx([a[1] for a in aims[: len(responses)]])
    last = responses[-1]
    assert last["finished"] and last["pitches_left"] == 0
    text = page.locator
    assert text("#score").inner_text() == str(last["score"])
    assert text("#pitches-left").inner_text() == "0"
    assert text("#last-call").inner_text() == last["call"].upper()
    for n in range(1, 10):
        want = "standing" if n in last["panels"] else "out"
        assert text(f'#board .panel[data-panel="{n}"]').get_attribute("data-state") == want
    s = last["stats"]
    assert text("#stat-pitches").inner_text() == str(s["pitches"])
    assert text("#stat-strikes").inner_text() == str(s["strikes"])
    assert text("#stat-balls").inner_text() == str(s["balls"])
    assert text("#stat-pct").inner_text() == f"{s['strike_pct']:.0f}%"
    assert text("#stat-speed").inner_text() == f"{s['avg_speed_mph']:.1f} mph"
    assert text("#zone-chart").get_attribute("data-count") == str(sum(x is not None for x, _, _ in s["locations"]))
    # the round is over: the end screen, this round among the high scores
    page.wait_for_selector("#end:not(.hidden)")
    page.wait_for_function("document.querySelectorAll('#end-scores tbody tr').length > 0")
    assert str(last["score"]) in text("#end-summary").inner_text()
    assert text("#end-scores tr.me").count() == 1 and "Keys" in text("#end-scores tr.me").inner_text()
    # the breakdown adds up to the server's score; the perfect round is stated
    rows = [[c.strip() for c in r.split("\t")] for r in text("#end-breakdown tbody tr").all_inner_texts()]
    assert rows[-1][0] == "Total" and rows[-1][-1] == str(last["score"])
    assert sum(int(r[-1]) for r in rows[:-1]) == last["score"]
    assert rows[0][1] == str(s["panels_out"]) and rows[1][1] == str(s["strikes"]) and rows[2][1] == str(len(last["lines"]))
    assert "A perfect round scores 1,480" in text("#end-perfect").inner_text()
    # another name and level, without reloading the page
    page.evaluate("window.__same_page = true")
    page.fill("#end-name", "Keys Two")
    page.click("#end-difficulty label:has(input[value=windy])")
    page.keyboard.press("Enter")  # and again
    page.wait_for_function(f"window.ballthrow.state.game !== {last['game']!r} && window.ballthrow.state.game")
    assert text("#pitches-left").inner_text() == "12"
    assert page.evaluate("window.__same_page") is True and text("#who").inner_text() == "Keys Two · windy"
    assert problems == []
    page.close()


def start_round(page, name="Typer"):
    page.keyboard.type(name)
    page.keyboard.press("Enter")
    page.wait_for_function("window.ballthrow.state.game !== null")


def test_space_throws_after_typing_in_a_field_and_kmh_is_reported_in_kmh(server, browser):
    page, problems = open_page(browser, server + "/?quality=low&tempo=12")
    start_round(page)
    page.select_option("#speed-unit", "kmh")
    page.fill("#speed", "150")
    page.focus("#speed")  # the caret in the field, as after typing
    page.keyboard.press("Space")
    page.wait_for_function("window.ballthrow.responses.length === 1 && !window.ballthrow.state.busy", timeout=120_000)
    r = page.evaluate("window.ballthrow.responses[0]")
    assert r["speed_mph"] * 1.609344 == pytest.approx(150, abs=4)  # the choice, within the release scatter
    assert r["pitch_number"] == 1
    page.fill("#spin", "2100")
    page.focus("#spin")
    page.keyboard.press("Space")
    page.wait_for_function("window.ballthrow.responses.length === 2 && !window.ballthrow.state.busy", timeout=120_000)
    assert page.evaluate("window.ballthrow.responses[1].pitch_number") == 2
    assert page.locator("#stat-speed").inner_text().endswith("km/h")  # in the unit the player chose
    assert problems == []
    page.close()


def test_a_bad_field_is_marked_in_the_players_unit_and_nothing_is_sent(server, browser):
    page, problems = open_page(browser, server + "/?quality=low&tempo=12")
    start_round(page, "Marks")
    page.fill("#speed", "")
    page.focus("#speed")
    page.keyboard.press("Space")  # empty: marked, never a silent 0
    page.wait_for_selector("#speed.invalid")
    assert page.locator("#field-error").inner_text() == "speed: enter a number of mph (20 .. 110)"
    assert page.get_attribute("#speed", "aria-invalid") == "true"
    assert page.evaluate("window.ballthrow.responses.length") == 0 and not page.evaluate("window.ballthrow.state.busy")
    page.fill("#speed", "90")  # typing clears the mark
    page.wait_for_function("!document.getElementById('speed').classList.contains('invalid')")
    # the server's check, in the unit chosen (the page's own range widened so the server sees 900 km/h)
    page.select_option("#speed-unit", "kmh")
    page.evaluate("window.ballthrow.state.config.limits.speed_kmh = [0, 1000]")
    page.fill("#speed", "900")
    page.click("#throw")
    page.wait_for_selector("#speed.invalid")
    assert page.locator("#field-error").inner_text() == "speed: 900 km/h is outside 32 .. 177 km/h"
    assert page.evaluate("window.ballthrow.responses.length") == 0
    assert page.evaluate("fetch(`/api/games/${window.ballthrow.state.game}`).then(r => r.json())")["pitches_left"] == 12
    assert problems == [] or all("400" in p for p in problems)  # the refused request is the console's only note
    page.close()


def test_software_graphics_and_a_slow_frame_rate_step_the_quality_down_and_say_so(server, browser):
    # auto (no ?quality): SwiftShader is a software renderer, so the page starts low and says so
    page, problems = open_page(browser, server + "/")
    q = page.evaluate("window.ballthrow.quality")
    assert q["asked"] == "auto" and q["low"] and "software graphics" in q["reason"].lower()
    assert "Software graphics detected" in page.locator("#quality-note").inner_text()
    page.close()
    # full quality forced, and the frame-rate check forced to fail: it steps down on its own
    page, problems2 = open_page(browser, server + "/?quality=high&fps=slow")
    assert not page.evaluate("window.ballthrow.quality.low")
    page.wait_for_function("window.ballthrow.quality.stepped === true", timeout=300_000)
    assert page.evaluate("window.ballthrow.quality.low")
    assert "Slow frame rate" in page.locator("#quality-note").inner_text()
    assert problems == [] and problems2 == []
    page.close()
