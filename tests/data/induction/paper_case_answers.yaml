# The seed's Figure 11 (the intention) and the object selection criteria that give Figure 13 (the
# cylinders' start positions become variables), as answers of the scripted oracle for paper_case.
intention:
  - group: OG1
    select: ["position(cyl1,(-68 240 530))", "in(cyl1,shelf9)", "type(cyl1,cylinder)"]
    reject: ["space(cylinder,(220 225 460))"]
  - group: OG2
    select: []
  - group: OG3
    select: []
  - group: OG4
    select: ["position(cyl2,(-70 180 530))", "in(cyl2,shelf10)", "type(cyl2,cylinder)"]
criteria:
  - group: OG1
    keep: ["on(cyl1,tray)", "type(cyl1,cylinder)"]
    drop: ["position(cyl1,(220 225 460))", "grip_counts(cyl1,2692)"]
    variables: [{constant: "(220 225 460)", name: p1}]
  - group: OG2
    keep: ["in(cub1,shelf10)", "type(cub1,cube)", "position(cub1,(-72 170 530))"]
  - group: OG4
    keep: ["on(cyl2,tray)", "type(cyl2,cylinder)"]
    variables: [{constant: "(307 65 460)", name: p2}]
# what the release places mean (issue 16): the cylinders' points; cub1 anywhere free on the tray
places:
  - {group: OG2, meaning: free}
