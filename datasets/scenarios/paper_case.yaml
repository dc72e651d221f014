# The seed's example (Friedrich et al., section 4, Figure 6; coordinates of Figures 10-13 in metres).
# Two cylinders go into the compartments shelf9 and shelf10 of a case. shelf10 is blocked by the cube
# cub1, which is moved out onto the tray first (it enables manipulation 4); the cube cub2 is moved on
# the tray needlessly.
#
# Sizes (not given by the seed) are chosen so that every number of the seed's figures holds:
#  - cubes 20 mm, cylinders 18 mm in diameter and 40 mm high (small parts for the PUMA 260's gripper,
#    which opens to 80 mm);
#  - cub1's tray target (225 205 460) lies 20.6 mm from cyl1's start (220 225 460): with these sizes
#    the cube's region there and the cylinder's region at cyl1's start are 1 mm apart, so freeing
#    cyl1's start does not make room for cub1 and Figure 13 keeps space(cube,(225 205 460));
#  - cub1 at (-72 170 530) in shelf10 overlaps a cylinder at shelf10's place (-70 180 530), so
#    space(cylinder,(-70 180 530)) is false until cub1 is out (the branch condition of Figure 12).
# cub2's start is not given by the seed: (180 140 460) on the tray, away from every other place.
# The seed's shelf10 positions lie 0.185-0.193 m from the base axis, slightly inside the 0.2 m used
# for the other scenarios; they are kept as printed.
name: paper_case
description: >
  Seed Figure 6: cylinders cyl1 and cyl2 from the tray into shelf9 and shelf10 of the case; cub1
  blocks shelf10 and is moved to the tray first; cub2 is moved needlessly.
world:
  types:
    cube: {box: [0.02, 0.02, 0.02]}
    cylinder: {cylinder: {radius: 0.009, height: 0.04}}
  objects:
    - {name: tray, type: tray, role: support, box: [0.24, 0.30, 0.01], position: [0.22, 0.16, 0.45]}
    - name: case
      type: case
      role: container
      box: [0.05, 0.13, 0.03]
      position: [-0.07, 0.21, 0.52]
      compartments:
        - {name: shelf9, type: shelf, floor: [0.0, 0.030, 0.010], size: [0.036, 0.044, 0.020], place: [0.002, 0.030, 0.010]}
        - {name: shelf10, type: shelf, floor: [0.0, -0.035, 0.010], size: [0.036, 0.044, 0.020], place: [0.0, -0.030, 0.010]}
    - {name: cyl1, type: cylinder, cylinder: {radius: 0.009, height: 0.04}, position: [0.220, 0.225, 0.460]}
    - {name: cub1, type: cube, box: [0.02, 0.02, 0.02], position: [-0.072, 0.170, 0.530]}
    - {name: cub2, type: cube, box: [0.02, 0.02, 0.02], position: [0.180, 0.140, 0.460]}
    - {name: cyl2, type: cylinder, cylinder: {radius: 0.009, height: 0.04}, position: [0.307, 0.065, 0.460]}
  manipulator: {position: [0.220, 0.092, 0.550], opening: 0.08}
script:
  - {object: cyl1, to_place: shelf9, role: intended, note: "arrow 1"}
  - {object: cub1, to_position: [0.225, 0.205, 0.460], role: enabling, enables: 4, note: "arrow 2: frees shelf10"}
  - {object: cub2, to_position: [0.125, 0.245, 0.460], role: needless, note: "arrow 3"}
  - {object: cyl2, to_place: shelf10, role: intended, note: "arrow 4"}
intention:
  # seed Figure 11
  goal:
    - "position(cyl1,(-68 240 530))"
    - "in(cyl1,shelf9)"
    - "type(cyl1,cylinder)"
    - "position(cyl2,(-70 180 530))"
    - "in(cyl2,shelf10)"
    - "type(cyl2,cylinder)"
  # seed Figure 13: the cylinders' start positions become variables (their position literals go);
  # cub1's criterion stays as it was
  criteria:
    - object: cyl1
      keep: ["on(cyl1,tray)", "type(cyl1,cylinder)"]
      variables: ["(220 225 460)"]
    - object: cub1
      keep: ["in(cub1,shelf10)", "type(cub1,cube)", "position(cub1,(-72 170 530))"]
    - object: cyl2
      keep: ["on(cyl2,tray)", "type(cyl2,cylinder)"]
      variables: ["(307 65 460)"]
  # what the release places mean (issue 16): the cylinders' exact points (seed Figure 11 gives
  # them); cub1 only has to get out of shelf10's way: any free place on the tray will do
  places:
    - {object: cyl1, meaning: point}
    - {object: cub1, meaning: free}
    - {object: cyl2, meaning: point}
variations:
  placements:
    # cyl1 (demonstrated at (220, 225)) stays within the PUMA's reach at transfer height (the
    # wrist centre within ~0.43 m of the shoulder; around x > 0.24 with y > 0.24 it is not) and
    # clear of cub1's demonstrated place (225, 205), which the induced plan's precondition asks to
    # be free: 300 draws, 0 unreachable (the earlier x 0.14-0.32, y 0.22-0.29 put 15 of 40 out of
    # reach)
    - {object: cyl1, x: !Uniform {min: 0.14, max: 0.225}, y: !Uniform {min: 0.225, max: 0.245}}
    # cyl2 (demonstrated at (307, 65)): beyond x 0.30 a novice's depart height (~530 mm) is out
    # of reach
    - {object: cyl2, x: !Uniform {min: 0.26, max: 0.30}, y: !Uniform {min: 0.03, max: 0.12}}
    - {object: cub2, x: !Uniform {min: 0.12, max: 0.20}, y: !Uniform {min: 0.03, max: 0.16}}
  compartments:
    # shelf10 is blocked by cub1 in half of the test worlds (the branch runs), free otherwise
    - compartment: shelf10
      occupied_probability: 0.5
      occupant: cub1
      free_region: {x: !Uniform {min: 0.12, max: 0.20}, y: !Uniform {min: 0.17, max: 0.20}, z: 0.46}
    # shelf9 is blocked in a few worlds: no plan can free it, refusing is correct
    - {compartment: shelf9, occupied_probability: 0.1, occupant_type: cube}
  distractors:
    - type: cube
      count: !Uniform {min: 0, max: 2.49}
      region: {x: !Uniform {min: 0.12, max: 0.32}, y: !Uniform {min: 0.03, max: 0.29}, z: 0.46}
