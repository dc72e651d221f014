format: rpd-knowledge-base
version: 1
plans:
  - name: paper_case
    file: paper_case.plan
    scenario: paper_case
    parameters:
      - cyl1
      - cub1
      - cyl2
      - p2
      - p7
    disjuncts: 2
    pre: "(on(?cyl1,tray) ^ type(?cyl1,cylinder) ^ space(cylinder,(-68 240 530)) ^ on(?cyl2,tray) ^ type(?cyl2,cylinder) ^ space(cylinder,(-70 180 530))) v (on(?cyl1,tray) ^ type(?cyl1,cylinder) ^ space(cylinder,(-68 240 530)) ^ on(?cyl2,tray) ^ type(?cyl2,cylinder) ^ in(?cub1,shelf10) ^ type(?cub1,cube) ^ position(?cub1,(-72 170 530)) ^ space(cube,(225 205 460)))"
    post: "position(?cyl1,(-68 240 530)) ^ in(?cyl1,shelf9) ^ type(?cyl1,cylinder) ^ position(?cyl2,(-70 180 530)) ^ in(?cyl2,shelf10) ^ type(?cyl2,cylinder)"
    groups:
      - plan: paper_case_OG1
        role: intended
        object: cyl1
        type: cylinder
        grasp_offset: [0, 0, 0.020000000000000018]
        place: [-0.068, 0.24, 0.53]
        place_support: shelf9
      - plan: paper_case_OG2
        role: conditioned
        object: cub1
        type: cube
        grasp_offset: [0, 0, 0.010000000000000009]
        place: [0.225, 0.205, 0.46]
        place_support: tray
      - plan: paper_case_OG4
        role: intended
        object: cyl2
        type: cylinder
        grasp_offset: [0, 0, 0.020000000000000018]
        place: [-0.07, 0.18, 0.53]
        place_support: shelf10
