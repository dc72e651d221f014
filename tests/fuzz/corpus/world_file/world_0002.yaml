types:
  cube:
    box: [0.02, 0.02, 0.02]
  cylinder:
    cylinder:
      radius: 0.009
      height: 0.04
objects:
  - name: tray
    type: tray
    role: support
    box: [0.24, 0.3, 0.01]
    position: [0.22, 0.16, 0.45]
    compartments:
      []
  - name: case
    type: case
    role: container
    box: [0.05, 0.13, 0.03]
    position: [-0.07, 0.21, 0.52]
    compartments:
      - name: shelf9
        type: shelf
        floor: [0, 0.03, 0.01]
        size: [0.036, 0.044, 0.02]
        place: [0.002, 0.03, 0.01]
      - name: shelf10
        type: shelf
        floor: [0, -0.035, 0.01]
        size: [0.036, 0.044, 0.02]
        place: [0, -0.03, 0.01]
  - name: shelf9_occupant1
    type: cube
    role: movable
    box: [0.02, 0.02, 0.02]
    position: [-0.068, 0.24, 0.53]
    compartments:
      []
  - name: cyl1
    type: cylinder
    role: movable
    cylinder:
      radius: 0.009
      height: 0.04
    position: [0.2095521231333796, 0.22665182452092753, 0.46]
    compartments:
      []
  - name: cyl2
    type: cylinder
    role: movable
    cylinder:
      radius: 0.009
      height: 0.04
    position: [0.2768492433522334, 0.11143552953111088, 0.46]
    compartments:
      []
  - name: cub2
    type: cube
    role: movable
    box: [0.02, 0.02, 0.02]
    position: [0.17904673598897014, 0.08700463597792374, 0.46]
    compartments:
      []
  - name: cub1
    type: cube
    role: movable
    box: [0.02, 0.02, 0.02]
    position: [0.1782091298290232, 0.19157505316034434, 0.46]
    compartments:
      []
  - name: distractor1
    type: cube
    role: movable
    box: [0.02, 0.02, 0.02]
    position: [0.14381596409757136, 0.238125336982637, 0.46]
    compartments:
      []
  - name: distractor2
    type: cube
    role: movable
    box: [0.02, 0.02, 0.02]
    position: [0.3066287307375603, 0.1285501802199694, 0.46]
    compartments:
      []
manipulator:
  position: [0.22, 0.092, 0.55]
  orientation: [6.123233995736766e-17, 1, 0, 0]
  opening: 0.08
  max_opening: 0.08
places: [[-0.068, 0.24, 0.53], [0.2095521231333796, 0.22665182452092753, 0.46], [0.2768492433522334, 0.11143552953111088, 0.46], [0.17904673598897014, 0.08700463597792374, 0.46], [0.1782091298290232, 0.19157505316034434, 0.46], [0.14381596409757136, 0.238125336982637, 0.46], [0.3066287307375603, 0.1285501802199694, 0.46]]
