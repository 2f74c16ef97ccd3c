# The time slider drives the time target (by default the first int property
# named timestep or current), clamps to the steps of the sequence, and plays.
source "$(dirname "$0")/lib.sh"
if ! registered SliceRenderer; then
  echo "SKIP: the SliceRenderer processor is not registered"
  exit 77
fi
cat >"$TMP/time.txt" <<SCRIPT
add VolumeSource source 40 40
set source.phantom golfball
set source.phantom_size 32
add SliceRenderer slice 40 160
add Canvas canvas 40 280
set canvas.size [64,64]
connect source.volume slice.volume
connect slice.image canvas.image
expect-status canvas ready
time 2
expect source.timestep 2
time 4000                 # clamped to the last step of the sequence
remember source.timestep
fail expect source.timestep 4000
time 0
remember source.timestep
speed 1000                # one step per frame
play
frames 3
pause
expect-changed source.timestep
fail time-target canvas.size   # not an int property
time-target slice.slice
time 5
expect slice.slice 5
SCRIPT
session 0 "the time slider sets, clamps and plays the time step" "$TMP/time.txt"
finish
