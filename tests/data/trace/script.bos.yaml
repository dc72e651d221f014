format: rpd-bo-sequence
format_version: 1
source: script
scenario: paper_case
bos:
  - kind: transfer
    start: [0.2, 0, 0.55]
    end: [0.22, 0.225, 0.5]
    yaw: 0
    grip_width: 0.08
    grip_counts: 4939
    group: 0
  - kind: approach
    start: [0.22, 0.225, 0.5]
    end: [0.22, 0.225, 0.47]
    yaw: 0
    grip_width: 0.08
    grip_counts: 4939
    group: 0
