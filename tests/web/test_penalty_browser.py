"""The shoot-out's page in a real browser: Debian's Chromium driven by Playwright (headless,
SwiftShader's WebGL2; no browser is ever downloaded). The page loads with no console error, its
3D canvas is not blank, and a whole shoot-out is played with the keyboard alone, the score,
tally and kick list on the page matching what the server returned. The fixtures are
tests/web/chromium.py's."""

import pytest
from chromium import browser, canvas_pixels, drawn, pytestmark, server  # noqa: F401 - fixtures, the skip rule
from test_web_browser import open_page


def test_page_loads_clean_and_draws_the_penalty_box(server, browser):
    page, problems = open_page(browser, server + "/penalty?quality=low")
    shot = drawn(page)  # the first frame, however long software WebGL takes
    assert shot.std() > 25  # not blank
    top, bottom = shot[: shot.shape[0] // 8].mean(axis=(0, 1)), shot[-shot.shape[0] // 3 :].mean(axis=(0, 1))
    assert top[2] > top[1] and bottom[1] > bottom[0] and bottom[1] > bottom[2]  # sky above, turf below
    assert len({tuple(c) for c in (shot[::16, ::16] // 32).reshape(-1, 3)}) > 8
    assert page.locator("#difficulty input").count() == 3 and page.locator("#scores tbody tr").count() >= 1
    assert page.locator("#tally .kick").count() == 5
    assert page.locator('#pages a[href="/"]').count() == 1  # the start screen offers the pitcher game
    assert problems == []
    page.close()
    pitcher, problems = open_page(browser, server + "/?quality=low")
    assert pitcher.locator('#pages a[href="/penalty"]').count() == 1  # and the pitcher's offers the shoot-out
    assert problems == []
    pitcher.close()


def test_a_full_shootout_with_the_keyboard_alone(server, browser):
    page, problems = open_page(browser, server + "/penalty?quality=low&tempo=20")
    page.keyboard.type("Keys")
    page.keyboard.press("Enter")
    page.wait_for_function("window.ballthrow.state.shootout !== null")
    # five different kicks: aim with the arrows, power W/S, curl A/D, top/back spin R/F
    plans = [["Shift+ArrowLeft"] * 8 + ["Shift+ArrowUp"] * 2 + ["a", "a"],
             ["Shift+ArrowRight"] * 16 + ["Shift+ArrowDown"] * 3 + ["w", "d"], ["Shift+ArrowLeft"] * 4 + ["r", "r", "r"],
             ["Shift+ArrowRight"] * 3 + ["ArrowUp"] * 2 + ["s", "s", "f"],
             ["Shift+ArrowLeft"] * 12 + ["Shift+ArrowDown", "Shift+W"]]  # fmt: skip
    asked = []
    for i, keys in enumerate(plans):
        for k in keys:
            page.keyboard.press(k)
        asked.append(page.evaluate("(() => { const s = window.ballthrow.state; return [s.aim.x, s.aim.z, s.speed, s.topspin, s.sidespin]; })()"))
        page.keyboard.press("Space")
        page.wait_for_function(
            f"window.ballthrow.responses.length === {i + 1} && !window.ballthrow.state.busy", timeout=120_000
        )
    responses = page.evaluate("window.ballthrow.responses")
    assert len(responses) == 5 and len({tuple(a) for a in asked}) == 5
    for a, r in zip(asked, responses, strict=True):
        got = r["asked"]
        assert [got["x_m"], got["z_m"], got["speed_kmh"], got["topspin_rps"], got["sidespin_rps"]] == pytest.approx(a)
    last = responses[-1]
    assert last["finished"] and last["kicks_left"] == 0 and len(last["tally"]) == 5
    text = page.locator
    assert text("#score").inner_text() == str(last["score"])
    assert text("#kicks-left").inner_text() == "0"
    assert text("#points").inner_text() == str(last["points"])
    assert text("#last-outcome").inner_text().lower() == last["tally"][-1]
    assert [text(f'#tally .kick[data-kick="{n}"]').get_attribute("data-outcome") for n in range(1, 6)] == last["tally"]
    items = text("#kick-list li")
    assert items.count() == 5
    for n, k in enumerate(last["kicks"]):
        assert items.nth(n).get_attribute("data-scored") == str(k["scored"]).lower()
        assert items.nth(n).locator("b").inner_text().lower() == ("goal" if k["scored"] else k["outcome"])
    assert text("#goal-chart").get_attribute("data-count") == str(sum(k["x_m"] is not None for k in last["kicks"]))
    # the shoot-out is over: the end screen, with this one among the high scores
    page.wait_for_selector("#end:not(.hidden)")
    page.wait_for_function("document.querySelectorAll('#end-scores tbody tr').length > 0")
    assert f"{last['score']} of 5" in text("#end-summary").inner_text()
    assert [text(f'#end-tally .kick[data-kick="{n}"]').get_attribute("data-outcome") for n in range(1, 6)] == last["tally"]
    assert text("#end-scores tr.me").count() == 1 and "Keys" in text("#end-scores tr.me").inner_text()
    # the breakdown adds up to the server's points; the perfect shoot-out is stated
    rows = [[c.strip() for c in r.split("\t")] for r in text("#end-breakdown tbody tr").all_inner_texts()]
    assert rows[-1][0] == "Total" and rows[-1][-1] == str(last["points"])
    assert sum(int(r[-1]) for r in rows[:-1]) == last["points"] and rows[0][1] == str(last["score"])
    assert "A perfect shoot-out scores 850" in text("#end-perfect").inner_text()
    # another name and level, without reloading the page
    page.evaluate("window.__same_page = true")
    page.fill("#end-name", "Kim Two")
    page.click("#end-difficulty label:has(input[value=hard])")
    page.keyboard.press("Enter")  # and again
    page.wait_for_function(f"window.ballthrow.state.shootout !== {last['shootout']!r} && window.ballthrow.state.shootout")
    assert text("#kicks-left").inner_text() == "5" and text("#score").inner_text() == "0"
    assert page.evaluate("window.__same_page") is True and text("#who").inner_text() == "Kim Two · hard"
    assert problems == []
    page.close()
