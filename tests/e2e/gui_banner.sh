#!/usr/bin/env bash
# End-to-end at 1024x600, a failed open seen where the eye is: with step 3
# open the left panel is taller than the window and scrolled down (to Flip
# and the joint list); a broken file then opened puts its error at the top
# of the panel, and the panel scrolls up to it, so its red first line (which
# file, why) is in view, not only the note under it. Dismiss clears it.
# Screenshots in OUT_DIR for a person to look at.
# Usage: gui_banner.sh MOTIONSKETCH DATA_DIR [OUT_DIR]
APP=$1 DATA=$2 OUTDIR=${3:-}
source "$(dirname "$0")/gui_lib.sh"
start_blank_session
# The left panel's first lines under the tab bar: x 10..280, y 64..104; how many red pixels (an error's colour).
top_red() { xdotool mousemove 1000 440; sleep 0.5; $PIX text 10 64 280 104 | cut -d' ' -f2; }

open_sketch "$DATA/walk39/mouse_run2_suggested.msketch.json"
grep -q "Opened .*mouse_run2_suggested" "$LOG" || fail "the run sketch did not open"
# Open puts the labelled sketch on step 3 (no header to click: one at step 3's old place would press its Flip).
xdotool mousemove 1000 440; sleep 0.4
$PIX button-row 50 131 280 149 >/dev/null || fail "Open did not land on step 3 (no step 3 header under steps 1 and 2)"
xdotool mousemove --sync 150 450; sleep 0.2
for _ in 1 2 3 4 5 6 7 8; do xdotool click 5; sleep 0.05; done  # the wheel: the panel scrolled to its end
sleep 0.5
shot banner_scrolled
[ "$(top_red)" -eq 0 ] || fail "red at the top of the scrolled panel before any error"

open_sketch "$DATA/broken.msketch.json"
grep -q "Could not open .*broken.msketch.json" "$LOG" || fail "the broken file did not fail to open"
shot banner_open_failed
red=$(top_red)
[ "$red" -gt 10 ] || fail "the open error's red first line is not at the top of the panel ($red red pixels there)"
echo "the open error is in view at the panel's top: ok"

y=$($PIX button-row 14 60 40 420) || fail "no Dismiss button in the left panel"
xdotool mousemove --sync 40 $((y + 8)); sleep 0.2; xdotool click 1; sleep 0.6
shot banner_dismissed
[ "$(top_red)" -eq 0 ] || fail "the panel's top is still red after Dismiss"
echo "dismissed: ok"
quit_app || fail "the program did not quit"
echo "PASS"
