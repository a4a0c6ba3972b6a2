#!/usr/bin/env python3
"""The studio driven as a user drives it: a real X server (Xvfb), the real binary, the mouse and the keyboard through
xdotool, the screen read back with xwd. Each scenario of the studio's trust issues is replayed and checked on what
the user sees (screenshots, saved as PNG in OUT_DIR for a look) and on the studio's UI map (gui/ui_map.h: where its
widgets are, what it holds).

  studio_scenarios.py STUDIO SAMPLES_DIR OUT_DIR [SCENARIO ...]

Scenarios: another-cloud, detect-without-skeleton, slider-drag, pick-point, complete-and-session (default: all).
Needs $DISPLAY (scripts/test.sh runs the tests under xvfb-run), xdotool and xwd. Exit 0 when every scenario passed.
Only the Python standard library is used.
"""

import json
import math
import os
import shutil
import signal
import struct
import subprocess
import sys
import tempfile
import time
import zlib

WINDOW = (1280, 800)


# ---- the screen ----------------------------------------------------------------------------------------------------

class Screen:
    """One xwd capture of the root window: width, height and RGB pixels."""

    def __init__(self):
        data = subprocess.run(["xwd", "-root", "-silent"], check=True, capture_output=True).stdout
        header = struct.unpack(">25I", data[:100])
        header_size, width, height = header[0], header[4], header[5]
        byte_order, bits_per_pixel, bytes_per_line, colours = header[7], header[11], header[12], header[19]
        if bits_per_pixel not in (24, 32):
            raise RuntimeError(f"xwd: {bits_per_pixel} bits per pixel, expected 24 or 32 (Xvfb depth 24)")
        self.width, self.height = width, height
        self._stride = bits_per_pixel // 8
        offset = header_size + colours * 12
        self._rows = [data[offset + y * bytes_per_line: offset + (y + 1) * bytes_per_line] for y in range(height)]
        self._bgr = byte_order == 0  # LSB first: B G R [X]

    def pixel(self, x, y):
        row = self._rows[y]
        k = self._stride * x
        if self._bgr:
            return row[k + 2], row[k + 1], row[k]
        return tuple(row[k + self._stride - 3: k + self._stride])

    def save_png(self, path, box=None):
        x0, y0, x1, y1 = box if box else (0, 0, self.width, self.height)
        raw = bytearray()
        for y in range(y0, y1):
            raw.append(0)
            for x in range(x0, x1):
                raw.extend(self.pixel(x, y))

        def chunk(kind, payload):
            block = kind + payload
            return struct.pack(">I", len(payload)) + block + struct.pack(">I", zlib.crc32(block) & 0xFFFFFFFF)

        with open(path, "wb") as out:
            out.write(b"\x89PNG\r\n\x1a\n")
            out.write(chunk(b"IHDR", struct.pack(">IIBBBBB", x1 - x0, y1 - y0, 8, 2, 0, 0, 0)))
            out.write(chunk(b"IDAT", zlib.compress(bytes(raw), 6)))
            out.write(chunk(b"IEND", b""))


def saturation(rgb):
    high, low = max(rgb), min(rgb)
    return 0.0 if high == 0 else (high - low) / high


def coloured_pixels(screen, box, step=3):
    """Pixels of `box` (x, y, w, h) that are strongly coloured, as a list of (x, y): the region colouring's points
    (the background, the plain colouring and the legend are grey)."""
    x0, y0, w, h = box
    found = []
    for y in range(y0 + 4, y0 + h - 4, step):
        for x in range(x0 + 4, x0 + w - 4, step):
            r, g, b = screen.pixel(x, y)
            if saturation((r, g, b)) > 0.45 and max(r, g, b) > 90:
                found.append((x, y))
    return found


# ---- the studio ----------------------------------------------------------------------------------------------------

class Failure(Exception):
    pass


def check(condition, message):
    if not condition:
        raise Failure(message)


def re_escape(text):
    """`text` as a literal in xdotool's (POSIX extended) regular expressions."""
    return "".join("\\" + c if c in r".^$*+?()[]{}|\\" else c for c in text)


def xdo(*arguments):
    subprocess.run(["xdotool", *map(str, arguments)], check=True)


class Studio:
    def __init__(self, binary, work, arguments, probes=()):
        self.work = work
        self.map = os.path.join(work, "ui.json")
        if os.path.exists(self.map):
            os.remove(self.map)
        env = dict(os.environ, SYMSKEL_STUDIO_UI_MAP=self.map,
                   SYMSKEL_STUDIO_UI_PROBES=";".join(",".join(map(str, p)) for p in probes),
                   HOME=work, XDG_CONFIG_HOME=os.path.join(work, "config"), XDG_DATA_HOME=os.path.join(work, "data"))
        env.pop("SESSION_MANAGER", None)
        size = f"{WINDOW[0]}x{WINDOW[1]}"
        self.process = subprocess.Popen([binary, "--size", size, "--no-recovery", *arguments], env=env,
                                        stdout=subprocess.DEVNULL, stderr=open(os.path.join(work, "studio.log"), "ab"))
        self.wait(lambda ui: True, "the studio's UI map", timeout=60)
        self.wait(lambda ui: not ui["state"]["busy"], "the studio to go idle", timeout=180)

    def ui(self):
        try:
            with open(self.map, encoding="utf-8") as stream:
                return json.load(stream)
        except (OSError, ValueError):
            return None

    def state(self):
        return self.ui()["state"]

    def wait(self, condition, what, timeout=120):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if self.process.poll() is not None:
                raise Failure(f"the studio exited ({self.process.returncode}) while waiting for {what}")
            ui = self.ui()
            if ui is not None and condition(ui):
                return ui
            time.sleep(0.1)
        raise Failure(f"timed out waiting for {what}; last state: {json.dumps((self.ui() or {}).get('state'))}")

    def settle(self, seconds=0.6):
        """Waits for the studio to be idle, then a little for the last frame."""
        time.sleep(0.3)
        self.wait(lambda ui: not ui["state"]["busy"], "the studio to go idle", timeout=180)
        time.sleep(seconds)
        return self.ui()

    def widget(self, name):
        rect = self.ui()["widgets"].get(name)
        check(rect is not None, f"no visible widget '{name}' in the UI map")
        return rect

    def click(self, x, y, button=1):
        xdo("mousemove", int(x), int(y))
        time.sleep(0.1)
        xdo("click", button)

    def click_widget(self, name):
        x, y, w, h = self.widget(name)
        self.click(x + w / 2, y + h / 2)

    def focus(self):
        """Gives the keyboard to the studio's front window (a dialog if one is open): Xvfb runs no window manager,
        so nothing else does."""
        windows = self.ui()["state"]["windows"]
        title = windows[-1]["title"] if windows else self.ui()["state"]["title"]
        found = subprocess.run(["xdotool", "search", "--onlyvisible", "--name", "^" + re_escape(title) + "$"],
                               capture_output=True, text=True).stdout.split()
        if found:
            subprocess.run(["xdotool", "windowfocus", "--sync", found[-1]], check=False)

    def key(self, *keys):
        self.focus()
        xdo("key", "--clearmodifiers", *keys)

    def type(self, text):
        self.focus()
        xdo("type", "--delay", 8, text)

    def dialog(self, title, timeout=20):
        return self.wait(lambda ui: any(w["title"] == title for w in ui["state"]["windows"]), f"the dialog '{title}'",
                         timeout)

    def file_dialog(self, title, path):
        """Types `path` into the file dialog `title` and accepts it, as a user does."""
        self.dialog(title)
        time.sleep(0.4)
        self.key("ctrl+a")
        self.type(path)
        time.sleep(0.2)
        self.key("Return")
        self.wait(lambda ui: all(w["title"] != title for w in ui["state"]["windows"]), f"'{title}' to close")

    def quit(self):
        if self.process.poll() is None:
            self.process.send_signal(signal.SIGTERM)
            try:
                self.process.wait(10)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait()


def view_box(studio):
    return studio.widget("view.3d")


def fraction_of_view(screen, box, pixels):
    """Width and height of the pixels' bounding box as fractions of the view's."""
    if not pixels:
        return 0.0, 0.0
    xs = [x for x, _ in pixels]
    ys = [y for _, y in pixels]
    return (max(xs) - min(xs)) / box[2], (max(ys) - min(ys)) / box[3]


# ---- inputs the scenarios make ---------------------------------------------------------------------------------------

def read_obj_vertices(path):
    points = []
    with open(path, encoding="utf-8") as stream:
        for line in stream:
            if line.startswith("v "):
                points.append(tuple(float(v) for v in line.split()[1:4]))
    return points


def write_xyz(path, points):
    with open(path, "w", encoding="utf-8") as out:
        for p in points:
            out.write(f"{p[0]:.6f} {p[1]:.6f} {p[2]:.6f}\n")


HOLE_CENTRE = (13.9, 14.0, -0.4)  # a ball cut out of the elephant's right shin (as tests/gui/completion_panel_test)
HOLE_RADIUS = 11.0


# ---- scenarios -------------------------------------------------------------------------------------------------------

def another_cloud(binary, samples, out, work):
    """Load the sample, then open another cloud: the sample's skeleton goes, the camera frames the new cloud."""
    elephant = read_obj_vertices(os.path.join(samples, "elephant.obj"))
    other = os.path.join(work, "other_cloud.xyz")
    # Another shape in another place at another scale: the elephant stretched, 40 times as large, far away.
    write_xyz(other, [(40 * x + 5000, 80 * y, 40 * z) for x, y, z in elephant])
    studio = Studio(binary, work, [os.path.join(samples, "elephant.obj"), os.path.join(samples, "elephant.tgf")])
    try:
        ui = studio.wait(lambda ui: ui["state"]["result_current"], "the sample's result")
        check(ui["state"]["skeleton_nodes"] > 0, "the sample opened without its skeleton")
        Screen().save_png(os.path.join(out, "1-sample.png"))
        studio.key("ctrl+o")
        studio.file_dialog("Open a point cloud or mesh", other)
        ui = studio.wait(lambda ui: ui["state"]["cloud"].endswith("other_cloud.xyz"), "the other cloud")
        ui = studio.settle()
        state = ui["state"]
        check(state["skeleton_nodes"] == 0, f"the elephant's skeleton stayed with the other cloud ({state})")
        check(not state["result_current"], "a result is shown for the other cloud without a skeleton")
        screen = Screen()
        screen.save_png(os.path.join(out, "1-another-cloud.png"))
        box = view_box(studio)
        # Plain colouring: the points are light grey; the camera must frame them (not a dot in a corner).
        light = []
        x0, y0, w, h = box
        for y in range(y0 + 4, y0 + h - 4, 3):
            for x in range(x0 + 4, x0 + w - 4, 3):
                r, g, b = screen.pixel(x, y)
                if min(r, g, b) > 150 and saturation((r, g, b)) < 0.2:
                    light.append((x, y))
        fx, fy = fraction_of_view(screen, box, light)
        check(max(fx, fy) > 0.45, f"the new cloud covers only {fx:.2f} × {fy:.2f} of the view: camera not refitted")
        # Undo brings the sample back, skeleton included (one step).
        studio.key("ctrl+z")
        studio.wait(lambda ui: ui["state"]["cloud"].endswith("elephant.obj") and ui["state"]["skeleton_nodes"] > 0,
                    "undo to restore the sample with its skeleton")
    finally:
        studio.quit()


def detect_without_skeleton(binary, samples, out, work):
    """A cloud without a skeleton: ▶ Detect (F5) extracts one and detects, and says so."""
    studio = Studio(binary, work, [os.path.join(samples, "elephant.obj")])
    try:
        check(studio.state()["skeleton_nodes"] == 0, "a skeleton came with the bare cloud")
        studio.click_widget("view.3d")  # the keyboard focus in the main window
        studio.key("F5")
        ui = studio.wait(lambda ui: ui["state"]["result_current"] and ui["state"]["skeleton_nodes"] > 0,
                         "F5 to extract a skeleton and detect", timeout=240)
        studio.settle()
        Screen().save_png(os.path.join(out, "2-detect-without-skeleton.png"))
        check(ui["state"]["regions"] > 0, "no regions after Detect")
    finally:
        studio.quit()


def slider_drag(binary, samples, out, work):
    """Drag a filter slider: every frame meanwhile shows region colours (the previous ones, dimmed, while the new
    result is computed), never the plain 'not computed' grey."""
    studio = Studio(binary, work, [os.path.join(samples, "elephant.obj"), os.path.join(samples, "elephant.tgf")])
    try:
        studio.wait(lambda ui: ui["state"]["result_current"], "the sample's result")
        ui = studio.settle()
        name = "profile.threshold.slider"
        handle = ui["sliders"].get(name)
        check(handle is not None, f"no slider {name} in the UI map (the Filters panel hidden?)")
        slider = ui["widgets"][name]
        box = view_box(studio)
        baseline = len(coloured_pixels(Screen(), box))
        check(baseline > 200, f"the region colouring shows only {baseline} coloured samples before the drag")
        x, y = handle[0] + handle[2] // 2, handle[1] + handle[3] // 2
        xdo("mousemove", x, y)
        time.sleep(0.2)
        xdo("mousedown", 1)
        worst = baseline
        frames = 0
        stale_seen = False
        end = slider[0] + slider[2] - handle[2]
        for step in range(1, 13):
            xdo("mousemove", int(x + (end - x) * step / 12), y)
            time.sleep(0.12)
            screen = Screen()
            count = len(coloured_pixels(screen, box))
            worst = min(worst, count)
            frames += 1
            notes = studio.state()["legend_notes"]
            stale_seen = stale_seen or any("updating" in note for note in notes)
            if step == 6:
                screen.save_png(os.path.join(out, "3-slider-drag.png"))
        xdo("mouseup", 1)
        studio.settle()
        Screen().save_png(os.path.join(out, "3-slider-released.png"))
        print(f"  slider drag: {frames} frames, coloured samples {worst} at worst against {baseline} before"
              f"{', the previous colouring dimmed while updating' if stale_seen else ''}")
        check(worst > 0.25 * baseline,
              f"a frame during the drag lost the region colours ({worst} coloured samples against {baseline})")
        check(studio.state()["result_current"], "no current result after the drag")
    finally:
        studio.quit()


def pick_point(binary, samples, out, work):
    """Click a point of the cloud: the card gives its index, region, partner; resting the mouse shows a tooltip."""
    studio = Studio(binary, work, [os.path.join(samples, "elephant.obj"), os.path.join(samples, "elephant.tgf")])
    try:
        studio.wait(lambda ui: ui["state"]["result_current"], "the sample's result")
        studio.settle()
        box = view_box(studio)
        # A point where the cloud is dense (away from the skeleton's overlay in the middle of the body).
        pixels = coloured_pixels(Screen(), box, step=5)
        check(pixels, "no coloured point in the view")
        cx = sum(x for x, _ in pixels) / len(pixels)
        cy = sum(y for _, y in pixels) / len(pixels)
        pixels.sort(key=lambda p: -math.hypot(p[0] - cx, p[1] - cy))
        target = pixels[len(pixels) // 4]
        studio.click(*target)
        ui = studio.wait(lambda ui: ui["state"]["inspected_point"] >= 0, "the click to inspect a point", timeout=10)
        check(ui["state"]["card_title"].startswith("Point "), f"the card reads '{ui['state']['card_title']}'")
        check(ui["state"]["selected_region"] >= 0, "the click did not select the point's region")
        time.sleep(0.4)
        Screen().save_png(os.path.join(out, "4-pick-point.png"))
        # Hover: move a little and rest.
        xdo("mousemove", target[0] + 2, target[1] + 1)
        ui = studio.wait(lambda ui: ui["state"]["tooltip"] != "", "the hover tooltip", timeout=5)
        check("partner" in ui["state"]["tooltip"] or "Point" in ui["state"]["tooltip"],
              f"the tooltip reads {ui['state']['tooltip']!r}")
        Screen().save_png(os.path.join(out, "4-hover.png"))
        # Measure: D, two clicks.
        studio.key("d")
        studio.click(*pixels[len(pixels) // 3])
        studio.click(*pixels[len(pixels) // 2])
        ui = studio.wait(lambda ui: ui["state"]["measured"] == 2, "two measured points", timeout=10)
        check(ui["state"]["card_title"] == "Distance", f"the measure card reads '{ui['state']['card_title']}'")
        time.sleep(0.4)
        Screen().save_png(os.path.join(out, "4-measure.png"))
    finally:
        studio.quit()


def complete_and_session(binary, samples, out, work):
    """Paint a hole, preview, accept, save the session, reopen it: the completed points and a painted hole are back.
    Quit then asks about the unsaved hole."""
    elephant = read_obj_vertices(os.path.join(samples, "elephant.obj"))
    holed = [p for p in elephant if math.dist(p, HOLE_CENTRE) > HOLE_RADIUS]
    cut = os.path.join(work, "elephant_cut.xyz")
    write_xyz(cut, holed)
    rim = [p for p in holed if math.dist(p, HOLE_CENTRE) <= HOLE_RADIUS + 3 and p[0] > HOLE_CENTRE[0] + 2]
    rim = rim[:: max(1, len(rim) // 12)][:12]
    studio = Studio(binary, work, [cut, os.path.join(samples, "elephant.tgf")], probes=rim)
    session = os.path.join(work, "completed.symskel")
    try:
        studio.wait(lambda ui: ui["state"]["result_current"], "the holed sample's result")
        # Looking along −x (the view toolbar's button): the right leg, with the hole, in front.
        studio.click_widget("button:−X")
        studio.settle()
        studio.key("b")  # Paint Hole
        studio.wait(lambda ui: ui["state"]["painting"], "the paint mode")
        time.sleep(0.3)
        probes = studio.state()["probes"]
        for x, y in probes:  # brush dabs on the hole's rim
            studio.click(x, y)
            time.sleep(0.05)
        ui = studio.wait(lambda ui: ui["state"]["holes"] >= 1, "the strokes to paint a hole", timeout=10)
        time.sleep(0.4)
        Screen().save_png(os.path.join(out, "5-painted.png"))
        studio.click_widget("completion.preview")
        ui = studio.wait(lambda ui: ui["state"]["preview_points"] > 0 and not ui["state"]["busy"], "the preview",
                         timeout=180)
        time.sleep(0.5)
        Screen().save_png(os.path.join(out, "5-preview.png"))
        studio.click_widget("completion.accept")
        ui = studio.wait(lambda ui: ui["state"]["synthesized"] > 0, "Accept")
        ui = studio.settle()
        Screen().save_png(os.path.join(out, "5-accepted.png"))
        points, synthesized = ui["state"]["points"], ui["state"]["synthesized"]
        # Paint another hole (not previewed), then save: the session keeps both the points and the hole.
        studio.key("b")
        studio.wait(lambda ui: ui["state"]["painting"], "the paint mode again")
        for x, y in probes[:4]:
            studio.click(x, y)
        studio.wait(lambda ui: ui["state"]["holes"] >= 1, "a painted hole on the completed cloud", timeout=10)
        studio.key("ctrl+s")
        studio.file_dialog("Save session", session)
        studio.wait(lambda ui: ui["state"]["session"] == session, "the session to be saved")
        check(os.path.exists(os.path.join(work, "completed.completed.ply")), "no completed scan beside the session")
    finally:
        studio.quit()

    reopened = Studio(binary, work, ["--open-session", session], probes=rim)
    try:
        ui = reopened.wait(lambda ui: ui["state"]["points"] > 0 and not ui["state"]["busy"], "the session")
        state = ui["state"]
        check(state["points"] == points and state["synthesized"] == synthesized,
              f"reopened: {state['points']} points, {state['synthesized']} synthesized; saved {points}, {synthesized}")
        ui = reopened.wait(lambda ui: ui["state"]["holes"] >= 1, "the painted hole back", timeout=20)
        reopened.settle()
        Screen().save_png(os.path.join(out, "5-reopened.png"))
        # Unsaved work: a new dab, then Quit asks.
        reopened.key("b")
        reopened.wait(lambda ui: ui["state"]["painting"], "the paint mode after reopening")
        painted = reopened.state()["painted_points"]
        for x, y in reopened.state()["probes"][4:8]:
            reopened.click(x, y)
        reopened.wait(lambda ui: ui["state"]["painted_points"] > painted, "the new dabs to paint", timeout=10)
        check(reopened.state()["unsaved_holes"], "the new dabs do not count as unsaved work")
        reopened.key("ctrl+q")
        reopened.dialog("Unsaved session", timeout=10)
        Screen().save_png(os.path.join(out, "5-quit-asks.png"))
        reopened.key("Escape")  # Cancel: the studio stays
        time.sleep(0.5)
        check(reopened.process.poll() is None, "the studio quit although Cancel was pressed")
    finally:
        reopened.quit()


SCENARIOS = {
    "another-cloud": another_cloud,
    "detect-without-skeleton": detect_without_skeleton,
    "slider-drag": slider_drag,
    "pick-point": pick_point,
    "complete-and-session": complete_and_session,
}


def main(argv):
    if len(argv) < 4:
        print(__doc__, file=sys.stderr)
        return 2
    binary, samples, out = argv[1], argv[2], argv[3]
    names = argv[4:] or list(SCENARIOS)
    for tool in ("xdotool", "xwd"):
        if shutil.which(tool) is None:
            print(f"studio_scenarios: {tool} not found (installer/setup.sh installs it)", file=sys.stderr)
            return 1
    if not os.environ.get("DISPLAY"):
        print("studio_scenarios: no $DISPLAY (run under xvfb-run, as scripts/test.sh does)", file=sys.stderr)
        return 1
    os.makedirs(out, exist_ok=True)
    failed = []
    for name in names:
        if name not in SCENARIOS:
            print(f"studio_scenarios: unknown scenario '{name}' (known: {', '.join(SCENARIOS)})", file=sys.stderr)
            return 2
        work = tempfile.mkdtemp(prefix=f"symskel-{name}-")
        started = time.monotonic()
        try:
            SCENARIOS[name](binary, samples, out, work)
            print(f"PASS {name} ({time.monotonic() - started:.1f} s; screenshots in {out})")
            shutil.rmtree(work, ignore_errors=True)
        except Failure as failure:
            print(f"FAIL {name}: {failure} (studio log and files in {work})")
            failed.append(name)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
