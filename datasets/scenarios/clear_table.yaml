# Clearing a table: every cube on the table goes into the bin; the cylinders on the table are left
# where they are. Three cubes are demonstrated (two cylinders stand among them); test worlds have
# one to six cubes and one to three cylinders. The intended program is a loop: while a cube is on
# the table, put it into the bin. The places inside the bin are not intended (any free place in
# the bin will do); the demonstration fills the bin's front row.
#
# The bin (90 x 60 mm inside) holds six cubes of 20 mm in two rows of three with room to spare
# (the cube at the demonstrated places may stand turned by up to 0.5 rad). Every place lies within
# the PUMA 260's reach: the bin 0.23-0.26 m from the base axis (floor at z = 0.44 m), the parts on
# the near part of the table (x 0.13-0.25, y 0.04-0.22, as in pallet.yaml; the far corner around
# x 0.28, y 0.23 is not reachable at transfer height). With the bin where sorting's bin_a is
# ((0, 0.30)) 9 of 80 novice demonstrations failed (the jaws drifted off centre of a cube after
# 5 alignments, a demonstrator effect); at (-0.05, 0.24) 2 of 80 did.
name: clear_table
description: >
  Every cube on the table into the bin (one to six cubes in test worlds); the cylinders on the
  table are left alone; a while loop over the cubes on the table.
world:
  types:
    cube: {box: [0.02, 0.02, 0.02]}
    cylinder: {cylinder: {radius: 0.009, height: 0.04}}
  objects:
    - {name: table, type: table, role: support, box: [0.24, 0.30, 0.01], position: [0.22, 0.16, 0.45]}
    - name: bin_box
      type: box
      role: container
      box: [0.10, 0.07, 0.03]
      position: [-0.05, 0.24, 0.43]
      compartments:
        - {name: bin, type: bin, floor: [0.0, 0.0, 0.01], size: [0.09, 0.06, 0.02]}
    - {name: cub1, type: cube, box: [0.02, 0.02, 0.02], position: [0.19, 0.08, 0.46]}
    - {name: cub2, type: cube, box: [0.02, 0.02, 0.02], position: [0.22, 0.14, 0.46]}
    - {name: cub3, type: cube, box: [0.02, 0.02, 0.02], position: [0.15, 0.20, 0.46]}
    - {name: cyl1, type: cylinder, cylinder: {radius: 0.009, height: 0.04}, position: [0.24, 0.07, 0.46]}
    - {name: cyl2, type: cylinder, cylinder: {radius: 0.009, height: 0.04}, position: [0.20, 0.19, 0.46]}
  manipulator: {position: [0.22, 0.09, 0.55], opening: 0.08}
script:
  - {object: cub1, to_position: [-0.078, 0.226, 0.44], role: intended}
  - {object: cub2, to_position: [-0.05, 0.226, 0.44], role: intended}
  - {object: cub3, to_position: [-0.022, 0.226, 0.44], role: intended}
intention:
  goal:
    - "in(cub1,bin)"
    - "type(cub1,cube)"
    - "in(cub2,bin)"
    - "type(cub2,cube)"
    - "in(cub3,bin)"
    - "type(cub3,cube)"
  # any cubes (test worlds have other counts and names)
  goal_variables: ["cub1", "cub2", "cub3"]
  criteria:
    - {object: cub1, keep: ["on(cub1,table)", "type(cub1,cube)"], variables: ["cub1", "(190 80 460)"]}
    - {object: cub2, keep: ["on(cub2,table)", "type(cub2,cube)"], variables: ["cub2", "(220 140 460)"]}
    - {object: cub3, keep: ["on(cub3,table)", "type(cub3,cube)"], variables: ["cub3", "(150 200 460)"]}
  loops:
    - {manipulations: [1, 2, 3], kind: while, condition: "on(?c,table) ^ type(?c,cube)", over: "the cubes on the table"}
variations:
  counts:
    # one to six cubes and one to three cylinders on the near part of the table
    - {template_object: cub1, count: !Uniform {min: 1, max: 6.49}, region: {x: !Uniform {min: 0.13, max: 0.25}, y: !Uniform {min: 0.04, max: 0.22}, z: 0.46}, name_prefix: cub}
    - {template_object: cyl1, count: !Uniform {min: 1, max: 3.49}, region: {x: !Uniform {min: 0.13, max: 0.25}, y: !Uniform {min: 0.04, max: 0.22}, z: 0.46}, name_prefix: cyl}
  placements:
    - {object: cub1, x: !Uniform {min: 0.13, max: 0.25}, y: !Uniform {min: 0.04, max: 0.22}, yaw: !Uniform {min: -0.5, max: 0.5}}
    - {object: cyl1, x: !Uniform {min: 0.13, max: 0.25}, y: !Uniform {min: 0.04, max: 0.22}}
