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
    pre: "(on(?cyl1,tray) ^ type(?cyl1,cylinder) ^ space(cylinder,(-68.564744 240.578926 530)) ^ on(?cyl2,tray) ^ type(?cyl2,cylinder) ^ space(cylinder,(-68.813023 180.092233 530))) v (on(?cyl1,tray) ^ type(?cyl1,cylinder) ^ space(cylinder,(-68.564744 240.578926 530)) ^ on(?cyl2,tray) ^ type(?cyl2,cylinder) ^ in(?cub1,shelf10) ^ type(?cub1,cube) ^ position(?cub1,(-72 170 530)) ^ space(cube,(225.237568 205.741169 460)))"
    post: "position(?cyl1,(-68.564744 240.578926 530)) ^ in(?cyl1,shelf9) ^ type(?cyl1,cylinder) ^ position(?cyl2,(-68.813023 180.092233 530)) ^ in(?cyl2,shelf10) ^ type(?cyl2,cylinder)"
    groups:
      - plan: paper_case_OG1
        role: intended
        object: cyl1
        type: cylinder
        grasp_offset: [-6.0587129943279194e-05, 4.1795096189900516e-05, 0.021388314380319573]
        place: [-0.06856474444642595, 0.24057892617997423, 0.53]
        place_support: shelf9
      - plan: paper_case_OG2
        role: conditioned
        object: cub1
        type: cube
        grasp_offset: [-0.00011764186857397829, 4.3560980897694446e-06, 0.010621179845347717]
        place: [0.22523756816798976, 0.20574116924537036, 0.46]
        place_support: tray
      - plan: paper_case_OG4
        role: intended
        object: cyl2
        type: cylinder
        grasp_offset: [0.0010174598749380093, 7.227769010086094e-05, 0.02013892771475645]
        place: [-0.06881302331129982, 0.18009223273341857, 0.53]
        place_support: shelf10
