# A scenario no demonstration can finish (tests/experiment/pipeline_test.cc): the part stands on
# the tray's far end, 0.62 m from the PUMA 260's base axis, beyond its reach (~0.5 m), so the
# operator's approach to it never arrives (phase_timeout). Its test worlds are the initial world
# with the part moved within reach: feasible, so a trial without a demonstration must count as
# failed in them.
name: unreachable_part
description: one cube, out of the arm's reach, to be put at a reachable point on the tray
world:
  types:
    cube: {box: [0.02, 0.02, 0.02]}
  objects:
    - {name: tray, type: tray, role: support, box: [0.60, 0.30, 0.01], position: [0.35, 0.16, 0.45]}
    - {name: cub1, type: cube, box: [0.02, 0.02, 0.02], position: [0.60, 0.16, 0.46]}
  manipulator: {position: [0.22, 0.09, 0.55], opening: 0.08}
script:
  - {object: cub1, to_position: [0.20, 0.10, 0.46], role: intended}
intention:
  goal: ["position(cub1,(200 100 460))"]
variations:
  placements:
    - {object: cub1, x: !Uniform {min: 0.16, max: 0.22}, y: !Uniform {min: 0.14, max: 0.18}}
