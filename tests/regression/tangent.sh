#!/bin/bash
# Consistent tangent: the assembled Jacobian equals a central finite-
# difference Jacobian of the assembled residual (relative difference
# < 1e-6 in each kind of block, dn/dw, dn/dpsi, dm/dw, dm/dpsi, against
# that kind's largest entry) at a random strongly deformed state (displacements up to 0.1 L/10,
# rotations up to 0.5 rad per cell) under the full load (t = endTime) of
# the curved 45-degree bend with its dead tip force, of the roll-up
# cantilever with its end moment (dead-moment end reconstruction) and of
# the cantilever with its follower tip force (load stiffness).
# Cases in $BEAMCONTACT_RUN (default tests/run)/tangent_<case>.
run="${BEAMCONTACT_RUN:-$(cd "$(dirname "$0")/../.." && pwd)/tests/run}"
case "$run" in /*) ;; *) run="$PWD/$run" ;; esac
cd "$(dirname "$0")/../.." || exit 1
source bin/tutorialFunctions
status=0
for c in arcCantilever rollUp followerLoad
do
    dir=$run/tangent_$c
    rm -rf "$dir" && mkdir -p "$dir"
    cp -r tutorials/beams/$c/{0,constant,system} "$dir"
    rm -rf "$dir/constant/polyMesh"
    (cd "$dir" && beamMesh > log.beamMesh 2>&1) || { echo "FAIL  $c: beamMesh failed (see $dir/log.beamMesh)"; status=1; continue; }
    scale=1
    [ $c = rollUp ] && scale=0.1
    if out=$(testBeamTangent -case "$dir" -displacement $scale -rotation 0.5 2>&1)
    then
        blocks=$(echo "$out" | sed -n 's/^\(d[nm]\/d[a-z]*\):.*relative difference = \(.*\)/\1 \2/p' | tr '\n' ',' | sed 's/,$//; s/,/, /g')
        echo "ok    $c: $(echo "$out" | grep 'largest relative difference') (per block kind, each against its own largest entry: $blocks)"
    else
        echo "FAIL  $c: $(echo "$out" | tail -3)"
        status=1
    fi
done
exit $status
