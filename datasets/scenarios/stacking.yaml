# Stacking: a tower of blocks (at (200, 200) mm, within the PUMA's reach; it was at (250, 250),
# where the third approach stalled). b1 is moved to the tower's place on the tray, b2 is put on b1 and b3
# on b2: the ungrips make on(b2,b1) and on(b3,b2), relations between the gripped object and the one
# it is placed on. The intended program puts the first block down and then loops: while a free
# block is on the tray, put it on the top of the tower.
name: stacking
description: >
  A tower of three blocks at (200 200 460): b1 to the tower's place, b2 on b1, b3 on b2; the
  intended program loops over the free blocks on the tray.
world:
  types:
    block: {box: [0.025, 0.025, 0.02]}
  objects:
    - {name: tray, type: tray, role: support, box: [0.24, 0.30, 0.01], position: [0.22, 0.16, 0.45]}
    - {name: b1, type: block, box: [0.025, 0.025, 0.02], position: [0.16, 0.14, 0.46]}
    - {name: b2, type: block, box: [0.025, 0.025, 0.02], position: [0.22, 0.08, 0.46], yaw: 0.3}
    - {name: b3, type: block, box: [0.025, 0.025, 0.02], position: [0.30, 0.12, 0.46]}
    - {name: k1, type: cylinder, cylinder: {radius: 0.009, height: 0.04}, position: [0.30, 0.24, 0.46]}
  manipulator: {position: [0.22, 0.09, 0.55], opening: 0.08}
script:
  - {object: b1, to_position: [0.20, 0.20, 0.46], to_yaw: 0.0, role: intended, note: "the tower's base"}
  - {object: b2, to_position: [0.20, 0.20, 0.48], to_yaw: 0.0, role: intended}
  - {object: b3, to_position: [0.20, 0.20, 0.50], to_yaw: 0.0, role: intended}
intention:
  goal:
    - "position(b1,(200 200 460))"
    - "on(b1,tray)"
    - "on(b2,b1)"
    - "on(b3,b2)"
    - "type(b1,block)"
    - "type(b2,block)"
    - "type(b3,block)"
  goal_variables: ["b1", "b2", "b3"]
  criteria:
    - {object: b1, keep: ["on(b1,tray)", "type(b1,block)"], variables: ["b1", "(160 140 460)"]}
    - {object: b2, keep: ["on(b2,tray)", "type(b2,block)"], variables: ["b2", "(220 80 460)"]}
    - {object: b3, keep: ["on(b3,tray)", "type(b3,block)"], variables: ["b3", "(300 120 460)"]}
  loops:
    - manipulations: [2, 3]
      kind: while
      condition: "on(?b,tray) ^ type(?b,block) ^ not on(?x,?b)"
      over: "the free blocks on the tray; each goes on the tower's top block"
variations:
  counts:
    # blocks within the PUMA's reach and off the tower's place (200, 200)
    - {template_object: b2, count: !Uniform {min: 2, max: 4.49}, region: {x: !Uniform {min: 0.13, max: 0.26}, y: !Uniform {min: 0.04, max: 0.17}, z: 0.46}, name_prefix: b}
  placements:
    - {object: b1, x: !Uniform {min: 0.13, max: 0.20}, y: !Uniform {min: 0.10, max: 0.18}, yaw: !Uniform {min: -0.5, max: 0.5}}
    - {object: k1, x: !Uniform {min: 0.26, max: 0.31}, y: !Uniform {min: 0.20, max: 0.28}}
  distractors:
    - {type: cylinder, count: !Uniform {min: 0, max: 2.49}, region: {x: !Uniform {min: 0.13, max: 0.26}, y: !Uniform {min: 0.04, max: 0.24}, z: 0.46}}
