# Loading a pallet: cubes from the tray into the slots of a pallet, three demonstrated repetitions
# (slot1, slot2, slot3 of a 2 x 3 pallet). The intended program is a loop that goes on while a cube
# is on the tray and a slot is empty. Test worlds vary the pallet (2..12 slots) and the number of
# cubes (1..12).
name: pallet
description: >
  Cubes from the tray into the slots of a pallet; three repetitions demonstrated; the intended
  program is a while loop over the cubes and the free slots.
world:
  types:
    cube: {box: [0.02, 0.02, 0.02]}
  objects:
    - {name: tray, type: tray, role: support, box: [0.24, 0.30, 0.01], position: [0.22, 0.16, 0.45]}
    - name: pal
      type: pallet
      role: container
      box: [0.12, 0.08, 0.01]
      position: [-0.02, 0.22, 0.45]  # every slot of the largest grid (3 x 4) within reach
      slots: {rows: 2, cols: 3, pitch: [0.04, 0.04], first: [-0.04, -0.02, 0.01], size: [0.035, 0.035, 0.03]}
    - {name: cub1, type: cube, box: [0.02, 0.02, 0.02], position: [0.18, 0.12, 0.46]}
    - {name: cub2, type: cube, box: [0.02, 0.02, 0.02], position: [0.24, 0.12, 0.46]}
    - {name: cub3, type: cube, box: [0.02, 0.02, 0.02], position: [0.30, 0.12, 0.46]}
    - {name: cub4, type: cube, box: [0.02, 0.02, 0.02], position: [0.22, 0.22, 0.46]}
  manipulator: {position: [0.22, 0.09, 0.55], opening: 0.08}
script:
  - {object: cub1, to_place: slot1, role: intended}
  - {object: cub2, to_place: slot2, role: intended}
  - {object: cub3, to_place: slot3, role: intended}
intention:
  goal:
    - "in(cub1,slot1)"
    - "type(cub1,cube)"
    - "in(cub2,slot2)"
    - "type(cub2,cube)"
    - "in(cub3,slot3)"
    - "type(cub3,cube)"
  goal_variables: ["cub1", "cub2", "cub3", "slot1", "slot2", "slot3"]
  criteria:
    - {object: cub1, keep: ["on(cub1,tray)", "type(cub1,cube)"], variables: ["cub1", "(180 120 460)"]}
    - {object: cub2, keep: ["on(cub2,tray)", "type(cub2,cube)"], variables: ["cub2", "(240 120 460)"]}
    - {object: cub3, keep: ["on(cub3,tray)", "type(cub3,cube)"], variables: ["cub3", "(300 120 460)"]}
  loops:
    - manipulations: [1, 2, 3]
      kind: while
      condition: "on(?c,tray) ^ type(?c,cube) ^ type(?s,slot) ^ not in(?x,?s)"
      over: "the cubes on the tray and the free slots of the pallet, in slot order"
variations:
  grids:
    # the pallet's body is resized to cover the grid with the same margin
    - {container: pal, rows: !Uniform {min: 1, max: 3.49}, cols: !Uniform {min: 2, max: 4.49}, min_slots: 2, max_slots: 12}
  counts:
    # cubes within the PUMA's reach (the tray's far corner is not: around x 0.28, y 0.23)
    - {template_object: cub1, count: !Uniform {min: 1, max: 12.49}, region: {x: !Uniform {min: 0.13, max: 0.25}, y: !Uniform {min: 0.04, max: 0.22}, z: 0.46}}
  compartments:
    - {compartment: slot1, occupied_probability: 0.2, occupant_type: cube}
