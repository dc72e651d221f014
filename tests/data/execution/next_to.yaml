# next_to (issue 16's place meaning, the end-to-end test tests/integration/rpd_next_to_test.cmake):
# b1 (a 30 mm base) goes to a station on the tray, b2 (a 25 mm block) beside it, 35 mm further
# along x (7.5 mm between them; the types tell the plan's two objects apart). The intention says b1's place is any free place on the tray and b2's is next to the
# block placed before it, so in a test world whose station is taken b1 goes to the free spot
# nearest to it and b2 follows it there; a cylinder on the spot beside b1 sends b2 to the nearest
# free spot that is still next to b1 (within 50 mm, world::kNextToDistance).
name: next_to
description: >
  A base and a block on a tray: b1 (the base) to a station (any free place near it), b2 next
  to b1.
world:
  types:
    base: {box: [0.03, 0.03, 0.02]}
    block: {box: [0.025, 0.025, 0.02]}
    cylinder: {cylinder: {radius: 0.009, height: 0.04}}
  objects:
    - {name: tray, type: tray, role: support, box: [0.24, 0.30, 0.01], position: [0.22, 0.16, 0.45]}
    - {name: b1, type: base, box: [0.03, 0.03, 0.02], position: [0.16, 0.08, 0.46]}
    - {name: b2, type: block, box: [0.025, 0.025, 0.02], position: [0.24, 0.08, 0.46]}
  manipulator: {position: [0.22, 0.09, 0.55], opening: 0.08}
script:
  - {object: b1, to_position: [0.18, 0.19, 0.46], to_yaw: 0.0, role: intended, note: "the station"}
  - {object: b2, to_position: [0.215, 0.19, 0.46], to_yaw: 0.0, role: intended, note: "beside b1"}
intention:
  goal:
    - "position(b1,(180 190 460))"
    - "on(b1,tray)"
    - "type(b1,base)"
    - "position(b2,(215 190 460))"
    - "on(b2,tray)"
    - "type(b2,block)"
  goal_variables: ["b1", "b2"]
  criteria:
    - {object: b1, keep: ["on(b1,tray)", "type(b1,base)"], variables: ["b1", "(160 80 460)"]}
    - {object: b2, keep: ["on(b2,tray)", "type(b2,block)"], variables: ["b2", "(240 80 460)"]}
  places:
    - {object: b1, meaning: free}
    - {object: b2, meaning: next_to}
variations:
  placements:
    - {object: b1, x: !Uniform {min: 0.13, max: 0.17}, y: !Uniform {min: 0.05, max: 0.10}}
    - {object: b2, x: !Uniform {min: 0.21, max: 0.25}, y: !Uniform {min: 0.05, max: 0.10}}
  distractors:
    # cylinders around the station: on b1's demonstrated place or on the spot beside it
    - {type: cylinder, count: !Uniform {min: 0, max: 2.49}, region: {x: !Uniform {min: 0.17, max: 0.23}, y: !Uniform {min: 0.17, max: 0.21}, z: 0.46}}
