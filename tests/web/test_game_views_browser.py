"""What the game pages show matches the call, in a real browser (Debian's Chromium, SwiftShader's
WebGL: a frame takes from a third of a second to seconds, so every wait is on the page's state):
the ball is drawn where it crossed the board or the goal line when the call appears, the crossing
is ringed on the board and dotted on the aim panel, the call is spelled out ("aimed 5, landed 5:
..."), the slow-motion replay plays (replaying, then done) and ends with the ball on the crossing,
a hit panel shakes the camera, the crowd swells only with the sound on, the zone chart's numbers
do not cover one another, and the layout holds at 1280 x 720 and on a phone (no title wraps, the
plate and the goal clear of the boxes over the 3D view). The fixtures are tests/web/chromium.py's."""

import json
import math

import pytest
from chromium import browser, canvas_pixels, drawn, open_page, pytestmark, server  # noqa: F401 - fixtures, the skip rule

IN = 0.0254
PLATE_FRONT_Y = 17 * IN
WIDE = {"width": 1280, "height": 720}
PHONE = {"width": 390, "height": 844}
SMALL = {"width": 800, "height": 560}
# counts every Web Audio buffer the page makes (its length, s) and every context it opens
COUNT_SOUNDS = """
window.__buffers = []; window.__contexts = 0;
const AC = window.AudioContext;
window.AudioContext = class extends AC { constructor(...a) { super(...a); window.__contexts++; } };
const make = BaseAudioContext.prototype.createBuffer;
BaseAudioContext.prototype.createBuffer = function (ch, n, rate) { window.__buffers.push(n / rate); return make.call(this, ch, n, rate); };
"""


def wait_idle(page, n, what="responses"):
    page.wait_for_function(f"window.ballthrow.{what}.length === {n} && !window.ballthrow.state.busy", timeout=180_000)


def cyan_near(shot, x, y, r, css_width=WIDE["width"]):
    """Whether the crossing ring's cyan (#36e0ff) is drawn within r CSS px of (x, y) (CSS px: the
    canvas may draw at another resolution, half of it once the page has stepped down)."""
    h, w = shot.shape[:2]
    k = w / css_width
    x, y, r = x * k, y * k, max(3.0, r * k)
    box = shot[max(0, int(y - r)) : min(h, int(y + r)), max(0, int(x - r)) : min(w, int(x + r))].reshape(-1, 3)
    return bool(((box[:, 0] < 140) & (box[:, 1] > 170) & (box[:, 2] > 200)).any())


def inside(pt, rect, pad=0.0):
    return rect["left"] - pad <= pt[0] <= rect["right"] + pad and rect["top"] - pad <= pt[1] <= rect["bottom"] + pad


def test_a_pitch_is_drawn_where_it_crossed_spelled_out_and_replayed(server, browser):
    page, problems = open_page(browser, server + "/?quality=low&tempo=12", WIDE)
    page.add_init_script(COUNT_SOUNDS)
    page.reload()
    page.wait_for_function("window.ballthrow && window.ballthrow.ready", timeout=120_000)
    page.evaluate("localStorage.setItem('ballthrow.muted', '0')")
    page.keyboard.type("Crossing")
    page.click("#difficulty label:has(input[value=calm])")
    page.click("#start-form button[type=submit]")
    page.wait_for_function("window.ballthrow.state.game !== null")
    page.keyboard.press("2")  # the catcher's view: where the issue saw panel 8 drawn and panel 5 called
    board = page.evaluate("window.ballthrow.state.config.board")
    for i in range(4):  # all at the same point: the calm level's pitches cross within an inch or two
        page.keyboard.press("Space")
        wait_idle(page, i + 1)
    responses, calls = page.evaluate("window.ballthrow.responses"), page.evaluate("window.ballthrow.calls")
    assert len(calls) == 4 and [c["how"] for c in calls] == ["live"] * 4
    for r, c in zip(responses, calls, strict=True):
        m = r["miss"]
        # the ball as drawn when the call appeared: on the board's plane, at the server's crossing
        assert c["ball"] == pytest.approx([r["plate_x_in"] * IN, PLATE_FRONT_Y, r["plate_z_in"] * IN], abs=1e-6)
        assert c["panel"] == r["panel"] and c["call"] == r["call"] and m["summary"] in c["text"]
        if m["landed_panel"] is not None:  # and on the screen, over the panel it crossed
            p = next(b for b in board if b["panel"] == m["landed_panel"])
            corners = [page.evaluate(f"window.ballthrow.project([{(p['x_in'] + sx * p['half_width_in']) * IN}, {PLATE_FRONT_Y}, {(p['z_in'] + sz * p['half_height_in']) * IN}])")
                       for sx in (-1, 1) for sz in (-1, 1)]  # fmt: skip
            xs, ys = [q[0] for q in corners], [q[1] for q in corners]
            assert min(xs) <= c["ballOnScreen"][0] <= max(xs) and min(ys) <= c["ballOnScreen"][1] <= max(ys)
        if r["panel"] is not None:  # the panel knocked out is one the ball touched: within its radius
            p = next(b for b in board if b["panel"] == r["panel"])
            dx = max(0.0, abs(r["plate_x_in"] - p["x_in"]) - p["half_width_in"])
            dz = max(0.0, abs(r["plate_z_in"] - p["z_in"]) - p["half_height_in"])
            assert math.hypot(dx, dz) <= 1.45 + 0.1
    last = responses[-1]
    assert page.locator("#call-detail").inner_text() == last["miss"]["summary"]
    assert page.locator("#last-call").evaluate("e => getComputedStyle(e).color") != "rgb(229, 72, 77)"  # not the error red
    assert page.locator("#aim").get_attribute("data-crossing")  # the last crossing, dotted on the aim panel
    # the crossing ringed on the board: the ring's cyan drawn where the crossing projects
    at = page.evaluate(f"window.ballthrow.project([{last['plate_x_in'] * IN}, {PLATE_FRONT_Y}, {last['plate_z_in'] * IN}])")
    drawn(page, ok=lambda shot: cyan_near(shot, at[0], at[1], 14), timeout=60)
    assert cyan_near(canvas_pixels(page), at[0], at[1], 14)
    # the numbers of four pitches at one point, each in a disc of its own, none covering another
    labels = json.loads(page.locator("#zone-chart").get_attribute("data-labels"))
    assert len(labels) == 4
    assert min(math.dist(a, b) for i, a in enumerate(labels) for b in labels[i + 1 :]) >= 12 - 0.2
    # juice: one shake per panel knocked out; the crowd swells on a strike (a noise buffer over a
    # second long; the page's other sounds are at most 0.35 s), with the sound on
    assert page.evaluate("window.ballthrow.shakes") == sum(r["panel"] is not None for r in responses)
    strikes = sum(r["call"] == "strike" for r in responses)
    assert strikes >= 1 and sum(b > 1.0 for b in page.evaluate("window.__buffers")) == strikes
    # the replay: slowly, from beside the board, the ball ending on the crossing
    page.keyboard.press("v")
    page.wait_for_function("document.body.dataset.replay === 'replaying'")
    page.wait_for_function("document.body.dataset.replay === 'done'", timeout=180_000)
    rep = page.evaluate("window.ballthrow.replays")
    assert len(rep) == 1 and rep[0]["pitch"] == last["pitch_number"] and rep[0]["frames"] >= 4
    assert rep[0]["ball"] == pytest.approx(rep[0]["crossing"], abs=1e-6)
    assert rep[0]["crossing"] == pytest.approx([last["plate_x_in"] * IN, PLATE_FRONT_Y, last["plate_z_in"] * IN], abs=1e-6)
    replayed = page.evaluate("window.ballthrow.calls")[-1]
    assert replayed["how"] == "replay" and last["miss"]["summary"] in replayed["text"]
    assert page.evaluate("window.ballthrow.state.camera") == "catcher"  # back to the player's camera
    assert problems == []
    page.close()


def test_muted_means_no_crowd(server, browser):
    page, problems = open_page(browser, server + "/?quality=low&tempo=12", WIDE)
    page.add_init_script(COUNT_SOUNDS + "localStorage.setItem('ballthrow.muted', '1');")
    page.reload()
    page.wait_for_function("window.ballthrow && window.ballthrow.ready", timeout=120_000)
    page.keyboard.type("Quiet")
    page.keyboard.press("Enter")
    page.wait_for_function("window.ballthrow.state.game !== null")
    page.keyboard.press("Space")
    wait_idle(page, 1)
    assert page.evaluate("window.__contexts") == 0 and page.evaluate("window.__buffers") == []
    assert problems == []
    page.close()


def test_a_kick_is_ringed_where_it_crossed_spelled_out_and_replayed(server, browser):
    page, problems = open_page(browser, server + "/penalty?quality=low&tempo=12", WIDE)
    page.keyboard.type("Replay")
    page.click("#difficulty label:has(input[value=easy])")
    page.click("#start-form button[type=submit]")
    page.wait_for_function("window.ballthrow.state.shootout !== null")
    for k in ["Shift+ArrowLeft"] * 8 + ["Shift+ArrowUp"] * 2:  # high, to the kicker's left: past an easy keeper
        page.keyboard.press(k)
    page.keyboard.press("Space")
    wait_idle(page, 1)
    r = page.evaluate("window.ballthrow.responses[0]")
    c = page.evaluate("window.ballthrow.calls[0]")
    assert c["outcome"] == r["outcome"] and r["miss"]["summary"] in c["text"]
    assert page.locator("#call-detail").inner_text() == r["miss"]["summary"]
    if r["crossing"] is not None:
        x, z = r["crossing"]["x_m"], r["crossing"]["z_m"]
        at = page.evaluate(f"window.ballthrow.project([{x}, -0.02, {z}])")
        drawn(page, ok=lambda shot: cyan_near(shot, at[0], at[1], 12), timeout=60)
        assert cyan_near(canvas_pixels(page), at[0], at[1], 12)
        if r["miss"]["crossing_m"] is not None:
            assert page.locator("#aim").get_attribute("data-crossing")
    page.click("#replay")
    page.wait_for_function("document.body.dataset.replay === 'replaying'")
    page.wait_for_function("document.body.dataset.replay === 'done'", timeout=180_000)
    rep = page.evaluate("window.ballthrow.replays")
    assert len(rep) == 1 and rep[0]["kick"] == r["kick_number"] and rep[0]["frames"] >= 5
    if r["scored"]:  # held on the goal line where it crossed
        assert rep[0]["ball"] == pytest.approx([r["crossing"]["x_m"], 0.0, r["crossing"]["z_m"]], abs=1e-6)
    assert page.evaluate("window.ballthrow.calls")[-1]["how"] == "replay"
    assert page.evaluate("window.ballthrow.state.camera") == "shootout"
    assert problems == []
    page.close()


def one_line(page, selector):
    """The element's content height (less padding and border) is one line of its text (it does not
    wrap), and its text fits its box."""
    return page.locator(selector).evaluate("""e => {
        const s = getComputedStyle(e), line = s.lineHeight === 'normal' ? 1.3 * parseFloat(s.fontSize) : parseFloat(s.lineHeight);
        const px = (k) => parseFloat(s[k]) || 0;
        const h = e.getBoundingClientRect().height - px('paddingTop') - px('paddingBottom') - px('borderTopWidth') - px('borderBottomWidth');
        return {ok: h < 1.5 * line && e.scrollWidth <= e.clientWidth + 1, height: h, line, text: e.innerText};
    }""")


@pytest.mark.parametrize("size", [WIDE, SMALL, PHONE], ids=["1280x720", "800x560", "390x844"])
def test_titles_stay_on_one_line_and_the_boxes_leave_the_plate_and_goal_in_view(server, browser, size):
    page, problems = open_page(browser, server + "/?quality=low", size)
    for sel in ["#hud .brand .title", "#start .card h1"]:
        assert (got := one_line(page, sel))["ok"], got
    page.keyboard.type("Layout")
    page.keyboard.press("Enter")
    page.wait_for_function("window.ballthrow.state.game !== null")
    for i in range(page.locator(".toolbar button").count()):
        assert (got := one_line(page, f".toolbar button >> nth={i}"))["ok"], got
        box = page.locator(f".toolbar button >> nth={i}").bounding_box()
        assert box["x"] >= 0 and box["x"] + box["width"] <= size["width"], (got["text"], box)  # none cut off
    boxes = {b: page.locator(b).bounding_box() for b in ("#stats", "#panel", "#hud")}
    boxes = {k: {"left": v["x"], "top": v["y"], "right": v["x"] + v["width"], "bottom": v["y"] + v["height"]} for k, v in boxes.items()}
    # where the board's middle, and the plate (its front edge, on the ground) seen from the side
    # and from the mound, are on the screen: in view, under none of the boxes
    cams = ["broadcast", "catcher", "pitcher", "side"] if size is WIDE else ["broadcast", "catcher", "side"]
    for cam in cams:
        page.evaluate(f"document.querySelector('[data-cam={cam}]').click()")
        for what, point in [("plate", [0, PLATE_FRONT_Y, 0]), ("board", [0, PLATE_FRONT_Y, 30 * IN])]:
            if what == "plate" and (cam not in ("side", "pitcher") or size is PHONE and cam != "side"):
                continue  # behind the plate (TV, catcher) it is under the board, off the bottom: the board must show
            x, y, front = page.evaluate(f"window.ballthrow.project({point})")
            assert front and 0 <= x <= size["width"] and 0 <= y <= size["height"], (cam, what, x, y)
            for name, rect in boxes.items():
                assert not inside((x, y), rect, pad=4), (cam, what, (x, y), name, rect)
    page.close()
    page, problems2 = open_page(browser, server + "/penalty?quality=low", size)
    for sel in ["#hud .brand .title", "#start .card h1"]:
        assert (got := one_line(page, sel))["ok"], got
    page.keyboard.type("Layout")
    page.keyboard.press("Enter")
    page.wait_for_function("window.ballthrow.state.shootout !== null")
    for i in range(page.locator(".toolbar button").count()):
        assert (got := one_line(page, f".toolbar button >> nth={i}"))["ok"], got
        box = page.locator(f".toolbar button >> nth={i}").bounding_box()
        assert box["x"] >= 0 and box["x"] + box["width"] <= size["width"], (got["text"], box)  # none cut off
    boxes = {b: page.locator(b).bounding_box() for b in ("#stats", "#panel", "#hud")}
    boxes = {k: {"left": v["x"], "top": v["y"], "right": v["x"] + v["width"], "bottom": v["y"] + v["height"]} for k, v in boxes.items()}
    for cam in ["shootout", "keeper"]:
        page.evaluate(f"document.querySelector('[data-cam={cam}]').click()")
        for point in ([0, 0, 1.22], [3.66, 0, 1.22], [-3.66, 0, 1.22]):  # the goal's middle and its posts
            x, y, front = page.evaluate(f"window.ballthrow.project({point})")
            assert front and 0 <= x <= size["width"] and 0 <= y <= size["height"], (cam, point, x, y)
            for name, rect in boxes.items():
                assert not inside((x, y), rect), (cam, point, (x, y), name, rect)
    assert problems == [] and problems2 == []
    page.close()
