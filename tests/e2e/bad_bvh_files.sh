# The BVH files of the command-line test (tests/e2e/cli.sh) and of
# bench/bench_bvh_check.sh: a good two-frame file and seven broken variants.
# Sourced; `good` holds the good file's text.
# shellcheck shell=bash
BVH_CASES="truncated short channel nonnumeric negative nan cut"
good='HIERARCHY
ROOT Hips
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  End Site
  {
    OFFSET 0 10 0
  }
}
MOTION
Frames: 2
Frame Time: 0.0333
0 0 0 0 0 0
1 1 1 1 1 1'
write_bvh_cases() {  # DIR: writes good.bvh and the BVH_CASES there
  printf '%s\n' "$good" > "$1/good.bvh"
  printf '%s\n' "${good/Frames: 2/Frames: 5}" > "$1/truncated.bvh"
  printf '%s\n' "${good/1 1 1 1 1 1/1 1 1}" > "$1/short.bvh"
  printf '%s\n' "${good/Zrotation/Qrotation}" > "$1/channel.bvh"
  printf '%s\n' "${good/1 1 1 1 1 1/1 x 1 1 1 1}" > "$1/nonnumeric.bvh"
  printf '%s\n' "${good/Frames: 2/Frames: -2}" > "$1/negative.bvh"
  printf '%s\n' "${good/1 1 1 1 1 1/1 1 nan 1 1 1}" > "$1/nan.bvh"
  head -c 100 "$1/good.bvh" > "$1/cut.bvh"
}
