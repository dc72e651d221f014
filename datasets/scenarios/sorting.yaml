# Sorting by type: the cubes go into bin_a of one box, the cylinders into bin_b of another. Two
# cubes and two cylinders are demonstrated, the cubes first; the intended program loops over the
# objects of each type left on the tray. The positions inside a bin are not intended (any place in
# the bin will do).
name: sorting
description: >
  Cubes and cylinders from the tray into two bins by type (cubes into bin_a, cylinders into
  bin_b); two loops, one per type.
world:
  types:
    cube: {box: [0.02, 0.02, 0.02]}
    cylinder: {cylinder: {radius: 0.009, height: 0.04}}
  objects:
    - {name: tray, type: tray, role: support, box: [0.24, 0.30, 0.01], position: [0.22, 0.16, 0.45]}
    - name: box_a
      type: box
      role: container
      box: [0.10, 0.06, 0.03]
      position: [0.0, 0.30, 0.43]
      compartments:
        - {name: bin_a, type: bin, floor: [0.0, 0.0, 0.01], size: [0.09, 0.05, 0.02]}
    - name: box_b
      type: box
      role: container
      box: [0.10, 0.06, 0.03]
      position: [-0.12, 0.24, 0.43]
      compartments:
        - {name: bin_b, type: bin, floor: [0.0, 0.0, 0.01], size: [0.09, 0.05, 0.02]}
    - {name: cub1, type: cube, box: [0.02, 0.02, 0.02], position: [0.18, 0.12, 0.46]}
    - {name: cyl1, type: cylinder, cylinder: {radius: 0.009, height: 0.04}, position: [0.20, 0.22, 0.46]}
    - {name: cub2, type: cube, box: [0.02, 0.02, 0.02], position: [0.24, 0.20, 0.46]}
    - {name: cyl2, type: cylinder, cylinder: {radius: 0.009, height: 0.04}, position: [0.28, 0.10, 0.46]}
  manipulator: {position: [0.22, 0.09, 0.55], opening: 0.08}
script:
  - {object: cub1, to_position: [-0.02, 0.30, 0.44], role: intended}
  - {object: cub2, to_position: [0.02, 0.30, 0.44], role: intended}
  - {object: cyl1, to_position: [-0.14, 0.24, 0.44], role: intended}
  - {object: cyl2, to_position: [-0.10, 0.24, 0.44], role: intended}
intention:
  goal:
    - "in(cub1,bin_a)"
    - "type(cub1,cube)"
    - "in(cub2,bin_a)"
    - "type(cub2,cube)"
    - "in(cyl1,bin_b)"
    - "type(cyl1,cylinder)"
    - "in(cyl2,bin_b)"
    - "type(cyl2,cylinder)"
  # any two cubes and any two cylinders (test worlds have other counts and names)
  goal_variables: ["cub1", "cub2", "cyl1", "cyl2"]
  criteria:
    - {object: cub1, keep: ["on(cub1,tray)", "type(cub1,cube)"], variables: ["cub1", "(180 120 460)"]}
    - {object: cub2, keep: ["on(cub2,tray)", "type(cub2,cube)"], variables: ["cub2", "(240 200 460)"]}
    - {object: cyl1, keep: ["on(cyl1,tray)", "type(cyl1,cylinder)"], variables: ["cyl1", "(200 220 460)"]}
    - {object: cyl2, keep: ["on(cyl2,tray)", "type(cyl2,cylinder)"], variables: ["cyl2", "(280 100 460)"]}
  loops:
    - {manipulations: [1, 2], kind: while, condition: "on(?c,tray) ^ type(?c,cube)", over: "the cubes on the tray"}
    - {manipulations: [3, 4], kind: while, condition: "on(?c,tray) ^ type(?c,cylinder)", over: "the cylinders on the tray"}
variations:
  counts:
    # the parts stand on the part of the tray the PUMA 260 reaches with the tool down from their
    # grasp up to 5 cm above them (transfer heights): x 0.13-0.27, y 0.04-0.20 (as in pallet.yaml
    # and kitting.yaml; tests/execution/scenario_reach_test.cc checks the corners). The tray's far
    # corner (toward (0.31, 0.28)) is beyond its reach (the wrist centre more
    # than ~0.44 m from the shoulder): drawn there, worlds were labelled feasible that no plan
    # could serve (ik_unreachable)
    - {template_object: cub1, count: !Uniform {min: 1, max: 4.49}, region: {x: !Uniform {min: 0.13, max: 0.27}, y: !Uniform {min: 0.04, max: 0.20}, z: 0.46}}
    - {template_object: cyl1, count: !Uniform {min: 1, max: 4.49}, region: {x: !Uniform {min: 0.13, max: 0.27}, y: !Uniform {min: 0.04, max: 0.20}, z: 0.46}}
  distractors:
    # cylinders standing in bin_a in a few worlds: a bin is never full with four parts, so the goal
    # stays reachable; the loops must not move them
    - {type: cylinder, count: !Uniform {min: 0, max: 1.2}, region: {x: !Uniform {min: -0.03, max: 0.03}, y: 0.30, z: 0.44}, name_prefix: stray}
