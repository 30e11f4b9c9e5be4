#!/usr/bin/env bash
# Accuracy sweep of vtloc-gtruth on its own synthetic images (needs python3):
#   tools/gtruth/accuracy_sweep.sh [path/to/vtloc-gtruth]     (default build/bin/vtloc-gtruth)
# Camera (f = 600 px, 640x480) looking straight down from height H; box 0.2 x 0.15 x 0.06 with
# the board on its top face, centre at z = 0.03, yaw 0.5 rad, tilt T (rad) about its y axis;
# pixel noise 4 grey levels, 3 seeds. One line per image: markers used, translation and rotation
# error of the object pose, RMS reprojection error.
set -uo pipefail
B=$(realpath "${1:-build/bin/vtloc-gtruth}")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
cam=600,600,319.5,239.5
for H in 0.35 0.5 0.7 0.9 1.1 1.3; do
  for T in 0 0.5 0.9; do
    for seed in 1 2 3; do
      pose="0.01,-0.01,0.03,0.5,$T,0"
      $B --render s.png --pose $pose --camera $cam --camera-pose 0,0,$H,0,0,3.141592653589793 \
         --object-size 0.2,0.15,0.06 --noise 4 --seed $seed > /dev/null || exit 1
      out=$($B --image s.png --camera $cam --camera-pose 0,0,$H,0,0,3.141592653589793 \
         --object-size 0.2,0.15,0.06 --json) || { echo "H=$H T=$T seed=$seed: no board"; continue; }
      python3 - "$out" "$pose" "$H" "$T" "$seed" <<'PY'
import json, sys, math
j = json.loads(sys.argv[1]); x,y,z,phi,th,psi = map(float, sys.argv[2].split(','))
def q_of(phi, th, psi):
    cz,sz,cy,sy,cx,sx = math.cos(phi/2),math.sin(phi/2),math.cos(th/2),math.sin(th/2),math.cos(psi/2),math.sin(psi/2)
    return (cz*cy*cx+sz*sy*sx, cz*cy*sx-sz*sy*cx, cz*sy*cx+sz*cy*sx, sz*cy*cx-cz*sy*sx)  # w,x,y,z
w,a,b,c = q_of(phi, th, psi); qx,qy,qz,qw = j["quaternion_xyzw"]
dot = abs(w*qw+a*qx+b*qy+c*qz); ang = 2*math.degrees(math.acos(min(1,dot)))
p = j["position"]; dt = math.dist(p, (x,y,z))*1e3
print(f"H={sys.argv[3]} tilt={sys.argv[4]} seed={sys.argv[5]} markers={j['markers']} dt={dt:.2f} mm dr={ang:.3f} deg rep={j['reprojection_error_px']:.3f} px")
PY
    done
  done
done
