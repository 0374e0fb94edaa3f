#!/usr/bin/env bash
# End-to-end at 1024x600: the status line's idle hint on the Sketch tab (how to zoom, pan and turn the canvas) is
# whole, not cut off with "..." at the counts (it ran to "right drag rotates the can..." in walk59's walk-through).
# The hint's ink must end well left of the room it has (the counts start at x 594; an elided line ends 12 px
# before them). Screenshot in OUT_DIR for a person to look at.
# Usage: gui_idlehint.sh MOTIONSKETCH [OUT_DIR]
APP=$1 OUTDIR=${2:-}
source "$(dirname "$0")/gui_lib.sh"
start_blank_session
# (the start's "Pen input: ..." note goes with the first stroke; then the line shows the hint)
draw_stroke 500 220 0 8 12
xdotool mousemove 1000 440; sleep 0.6
shot idlehint
read -r RIGHT RED < <(python3 "$(dirname "$0")/x_pixels.py" text 4 572 590 590)
echo "the status line's text ends at x $RIGHT"
[ "$RIGHT" -gt 200 ] || fail "no hint on the status line (its text ends at x $RIGHT)"
[ "$RIGHT" -lt 560 ] || fail "the idle hint runs to x $RIGHT, into the room's end: cut off with '...'"
echo "the idle hint is whole at 1024x600: ok"
quit_app || fail "the program did not quit"
echo "PASS"
