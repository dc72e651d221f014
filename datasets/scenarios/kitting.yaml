# Kitting: a kit has one slot per part type (a cube, a cylinder, a bar); one part of each type is
# taken from the tray into the slot of its type. The kit comes from an earlier station that
# sometimes leaves the wrong part in the cube slot: in the demonstrated kit a cylinder (cylw) sits
# there and is first cleared onto the tray (it enables manipulation 2). The intended program:
# clear the cube slot when it is not free, then one cube, one cylinder and one bar into their
# slots.
#
# Typed slots are compartments of the kit with their own type (cube_slot, cylinder_slot,
# bar_slot): type(kslot_cube,cube_slot) is a relation like type(shelf9,shelf). The slots are sized
# for their part with a few millimetres of play; the cube slot is wide enough for a cylinder
# (the wrong part fits there, as it does in a real kit), the bar's slot is long and narrow.
# Every place lies within the PUMA 260's reach: the slots 0.24-0.26 m from the base axis (floors
# at z = 0.44 m), the parts on the near part of the tray (x 0.13-0.25, y 0.04-0.22, as in
# pallet.yaml). With the kit where sorting's bin_a is ((-0.01, 0.29)) 29 of 40 novice
# demonstrations failed (the jaws drifted off centre of a part after 5 alignments, mostly of cylw
# in its slot: a demonstrator effect); at (-0.05, 0.24) 5 of 80 did. The effect was the
# demonstrator aligning the jaws along a world axis while they were tilted (framework/demo/README.md);
# centred along the jaws, 1 of 40 fails with the kit at (-0.01, 0.29) (a grip that caught nothing).
name: kitting
description: >
  Parts of three types (cube, cylinder, bar) from the tray into a kit with a slot per type; the
  cube slot sometimes holds a wrong part (a cylinder), which is cleared onto the tray first.
world:
  types:
    cube: {box: [0.02, 0.02, 0.02]}
    cylinder: {cylinder: {radius: 0.009, height: 0.04}}
    bar: {box: [0.04, 0.016, 0.016]}
  objects:
    - {name: tray, type: tray, role: support, box: [0.24, 0.30, 0.01], position: [0.22, 0.16, 0.45]}
    - name: kit
      type: kit
      role: container
      box: [0.13, 0.05, 0.03]
      position: [-0.05, 0.24, 0.43]
      compartments:
        - {name: kslot_cube, type: cube_slot, floor: [-0.045, 0.0, 0.01], size: [0.026, 0.026, 0.02]}
        - {name: kslot_cyl, type: cylinder_slot, floor: [-0.01, 0.0, 0.01], size: [0.024, 0.024, 0.02]}
        - {name: kslot_bar, type: bar_slot, floor: [0.03, 0.0, 0.01], size: [0.046, 0.022, 0.02]}
    - {name: cylw, type: cylinder, cylinder: {radius: 0.009, height: 0.04}, at: kslot_cube}
    - {name: cub1, type: cube, box: [0.02, 0.02, 0.02], position: [0.18, 0.10, 0.46]}
    - {name: cyl1, type: cylinder, cylinder: {radius: 0.009, height: 0.04}, position: [0.22, 0.08, 0.46]}
    - {name: bar1, type: bar, box: [0.04, 0.016, 0.016], position: [0.18, 0.18, 0.46]}
  manipulator: {position: [0.22, 0.09, 0.55], opening: 0.08}
script:
  - {object: cylw, to_position: [0.24, 0.15, 0.46], role: enabling, enables: 2, note: "clears the cube slot"}
  - {object: cub1, to_place: kslot_cube, role: intended}
  - {object: cyl1, to_place: kslot_cyl, role: intended}
  - {object: bar1, to_place: kslot_bar, role: intended}
intention:
  goal:
    - "in(cub1,kslot_cube)"
    - "type(cub1,cube)"
    - "in(cyl1,kslot_cyl)"
    - "type(cyl1,cylinder)"
    - "in(bar1,kslot_bar)"
    - "type(bar1,bar)"
  # any cube, cylinder and bar (test worlds have other counts and names); the slots stay
  goal_variables: ["cub1", "cyl1", "bar1"]
  criteria:
    # the part in the cube slot, whatever it is (its place stays: it is the cube's target)
    - {object: cylw, keep: ["in(cylw,kslot_cube)"], variables: ["cylw"]}
    - {object: cub1, keep: ["on(cub1,tray)", "type(cub1,cube)"], variables: ["cub1", "(180 100 460)"]}
    - {object: cyl1, keep: ["on(cyl1,tray)", "type(cyl1,cylinder)"], variables: ["cyl1", "(220 80 460)"]}
    - {object: bar1, keep: ["on(bar1,tray)", "type(bar1,bar)"], variables: ["bar1", "(180 180 460)"]}
  # what the release places mean (issue 16): the wrong part only has to leave the cube slot, onto
  # any free place on the tray (the point it was demonstrated at may hold a part in a test world);
  # the parts go into their slots (free, the default for a goal's in(...))
  places:
    - {object: cylw, meaning: free}
variations:
  compartments:
    # the wrong part is in the cube slot in half of the test worlds; otherwise cylw stands on
    # the tray as one more cylinder
    - compartment: kslot_cube
      occupied_probability: 0.5
      occupant: cylw
      free_region: {x: !Uniform {min: 0.13, max: 0.25}, y: !Uniform {min: 0.04, max: 0.22}, z: 0.46}
  counts:
    # one to three parts of each type on the near part of the tray
    - {template_object: cub1, count: !Uniform {min: 1, max: 3.49}, region: {x: !Uniform {min: 0.13, max: 0.25}, y: !Uniform {min: 0.04, max: 0.22}, z: 0.46}, name_prefix: cub}
    - {template_object: cyl1, count: !Uniform {min: 1, max: 3.49}, region: {x: !Uniform {min: 0.13, max: 0.25}, y: !Uniform {min: 0.04, max: 0.22}, z: 0.46}, name_prefix: cyl}
    - {template_object: bar1, count: !Uniform {min: 1, max: 2.49}, region: {x: !Uniform {min: 0.13, max: 0.25}, y: !Uniform {min: 0.04, max: 0.22}, z: 0.46}, name_prefix: bar}
  placements:
    - {object: cub1, x: !Uniform {min: 0.13, max: 0.25}, y: !Uniform {min: 0.04, max: 0.22}}
    - {object: cyl1, x: !Uniform {min: 0.13, max: 0.25}, y: !Uniform {min: 0.04, max: 0.22}}
    - {object: bar1, x: !Uniform {min: 0.13, max: 0.25}, y: !Uniform {min: 0.04, max: 0.22}, yaw: !Uniform {min: -0.5, max: 0.5}}
