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
  - name: cub1
    type: cube
    role: movable
    box: [0.02, 0.02, 0.02]
    position: [-0.072, 0.17, 0.53]
    compartments:
      []
  - name: cyl1
    type: cylinder
    role: movable
    cylinder:
      radius: 0.009
      height: 0.04
    position: [0.1464101031309101, 0.2375798097350385, 0.46]
    compartments:
      []
  - name: cyl2
    type: cylinder
    role: movable
    cylinder:
      radius: 0.009
      height: 0.04
    position: [0.2852183229742382, 0.11536972726013013, 0.46]
    compartments:
      []
  - name: cub2
    type: cube
    role: movable
    box: [0.02, 0.02, 0.02]
    position: [0.15293450496070207, 0.1180920904793562, 0.46]
    compartments:
      []
  - name: distractor1
    type: cube
    role: movable
    box: [0.02, 0.02, 0.02]
    position: [0.3007768059392001, 0.035644718325189166, 0.46]
    compartments:
      []
manipulator:
  position: [0.22, 0.092, 0.55]
  orientation: [6.123233995736766e-17, 1, 0, 0]
  opening: 0.08
  max_opening: 0.08
places: [[-0.072, 0.17, 0.53], [0.1464101031309101, 0.2375798097350385, 0.46], [0.2852183229742382, 0.11536972726013013, 0.46], [0.15293450496070207, 0.1180920904793562, 0.46], [0.3007768059392001, 0.035644718325189166, 0.46]]
