# Reads screen pixels straight from the X server (libX11 through ctypes, no
# screenshot file), fast enough to catch a button that shows for half a second.
#   x_pixels.py wait-button X0 Y0 X1 Y1 [TIMEOUT_S]
#     waits until the rectangle [X0,X1) x [Y0,Y1) (root window pixels) is
#     mostly button-coloured (ImGui's blue: blue well above red, not the dark
#     panel background); prints the time it took; exit 1 on timeout.
#   x_pixels.py click-when-button X0 Y0 X1 Y1 CX CY [TIMEOUT_S]
#     prints "ready" once it watches, then as wait-button; when the button is
#     drawn, clicks it at (CX, CY) with the XTest extension (what xdotool
#     uses), from this process: no program start between seeing and clicking.
#   x_pixels.py mean X0 Y0 X1 Y1
#     prints the rectangle's mean R G B.
#   x_pixels.py text X0 Y0 X1 Y1
#     prints "RIGHT RED": the rightmost x of pixels unlike the rectangle's
#     background (its commonest colour; X0 when none) and how many of them
#     are red (an error's colour), every second pixel counted.
#   x_pixels.py button-row X0 Y0 X1 Y1
#     prints the first y whose row of the rectangle is button-coloured; exit 1 when none.
#   x_pixels.py colour-row X0 Y0 X1 Y1 R G B [TOL]
#     prints the first y whose row of the rectangle has 3 or more pixels within TOL of R G B (text of that colour
#     starts there); exit 1 when none.
#   x_pixels.py colour X0 Y0 X1 Y1 R G B [TOL]
#     prints how many of the rectangle's pixels (every second one counted) are within TOL (default 40, the sum
#     of the channels' differences) of R G B.
import ctypes
import ctypes.util
import os
import sys
import time

x11 = ctypes.cdll.LoadLibrary(ctypes.util.find_library("X11") or "libX11.so.6")
x11.XOpenDisplay.restype = ctypes.c_void_p
x11.XOpenDisplay.argtypes = [ctypes.c_char_p]
x11.XDefaultRootWindow.restype = ctypes.c_ulong
x11.XDefaultRootWindow.argtypes = [ctypes.c_void_p]
x11.XGetImage.restype = ctypes.c_void_p
x11.XGetImage.argtypes = [ctypes.c_void_p, ctypes.c_ulong, ctypes.c_int, ctypes.c_int, ctypes.c_uint, ctypes.c_uint,
                          ctypes.c_ulong, ctypes.c_int]
x11.XGetPixel.restype = ctypes.c_ulong
x11.XGetPixel.argtypes = [ctypes.c_void_p, ctypes.c_int, ctypes.c_int]
x11.XDestroyImage.argtypes = [ctypes.c_void_p]
ALL_PLANES, Z_PIXMAP = 0xFFFFFFFF, 2

display = x11.XOpenDisplay(os.environ.get("DISPLAY", "").encode())
if not display:
    sys.exit("x_pixels: cannot open display " + os.environ.get("DISPLAY", ""))
root = x11.XDefaultRootWindow(display)


def pixels(x0, y0, x1, y1):
    """(r, g, b) of every second pixel of the rectangle (24-bit TrueColor)."""
    img = x11.XGetImage(display, root, x0, y0, x1 - x0, y1 - y0, ALL_PLANES, Z_PIXMAP)
    if not img:
        sys.exit("x_pixels: XGetImage failed")
    out = []
    for y in range(0, y1 - y0, 2):
        for x in range(0, x1 - x0, 2):
            p = x11.XGetPixel(img, x, y)
            out.append(((p >> 16) & 255, (p >> 8) & 255, p & 255))
    x11.XDestroyImage(img)
    return out


def is_button(rgb):
    r, g, b = rgb
    return b >= 90 and b - r >= 40


def load_xtest():
    global xtst
    xtst = ctypes.cdll.LoadLibrary(ctypes.util.find_library("Xtst") or "libXtst.so.6")
    xtst.XTestFakeMotionEvent.argtypes = [ctypes.c_void_p, ctypes.c_int, ctypes.c_int, ctypes.c_int, ctypes.c_ulong]
    xtst.XTestFakeButtonEvent.argtypes = [ctypes.c_void_p, ctypes.c_uint, ctypes.c_int, ctypes.c_ulong]
    x11.XSync.argtypes = [ctypes.c_void_p, ctypes.c_int]


def click(x, y):
    # XSync, not XFlush: each event is processed by the server before the
    # next (and before this process exits), so a release is never lost.
    xtst.XTestFakeMotionEvent(display, -1, x, y, 0)
    x11.XSync(display, 0)
    time.sleep(0.02)  # (a frame sees the pointer over the button before the press, as with a hand)
    xtst.XTestFakeButtonEvent(display, 1, 1, 0)
    x11.XSync(display, 0)
    time.sleep(0.02)
    xtst.XTestFakeButtonEvent(display, 1, 0, 0)
    x11.XSync(display, 0)


def main():
    cmd, x0, y0, x1, y1 = sys.argv[1], *map(int, sys.argv[2:6])
    if cmd == "mean":
        px = pixels(x0, y0, x1, y1)
        print(*(round(sum(p[i] for p in px) / len(px)) for i in range(3)))
        return 0
    if cmd == "text":
        w = (x1 - x0 + 1) // 2
        px = pixels(x0, y0, x1, y1)
        bg = max(set(px), key=px.count)
        ink = [i for i, p in enumerate(px) if sum(abs(a - b) for a, b in zip(p, bg)) > 60]
        right = max((x0 + 2 * (i % w) for i in ink), default=x0)
        print(right, sum(1 for i in ink if px[i][0] - px[i][2] > 80))
        return 0
    if cmd == "colour":
        want = tuple(map(int, sys.argv[6:9]))
        tol = int(sys.argv[9]) if len(sys.argv) > 9 else 40
        print(sum(1 for p in pixels(x0, y0, x1, y1) if sum(abs(a - b) for a, b in zip(p, want)) <= tol))
        return 0
    if cmd == "colour-row":
        want = tuple(map(int, sys.argv[6:9]))
        tol = int(sys.argv[9]) if len(sys.argv) > 9 else 40
        for y in range(y0, y1):
            if sum(1 for p in pixels(x0, y, x1, y + 1) if sum(abs(a - b) for a, b in zip(p, want)) <= tol) >= 3:
                print(y)
                return 0
        return 1
    if cmd == "button-row":
        for y in range(y0, y1):
            row = pixels(x0, y, x1, y + 1)
            if sum(map(is_button, row)) >= 0.9 * len(row):
                print(y)
                return 0
        return 1
    target = None
    if cmd == "click-when-button":
        target = (int(sys.argv[6]), int(sys.argv[7]))
        del sys.argv[6:8]
        load_xtest()
        pixels(x0, y0, x1, y1)
        print("ready", flush=True)
    timeout = float(sys.argv[6]) if len(sys.argv) > 6 else 10
    t0 = time.monotonic()
    while True:  # (at least one look: a timeout of 0 asks "is it there now?")
        px = pixels(x0, y0, x1, y1)
        if sum(map(is_button, px)) >= 0.6 * len(px):
            seen = time.monotonic() - t0
            if target:
                click(*target)
            print("drawn after %.0f ms" % (1000 * seen) +
                  (", clicked %.0f ms later" % (1000 * (time.monotonic() - t0 - seen)) if target else ""), flush=True)
            return 0
        if time.monotonic() - t0 >= timeout:
            break
        time.sleep(0.005)
    print("no button within %.1f s" % timeout)
    return 1


sys.exit(main())
