format: rpd-bo-sequence
format_version: 1
source: segmenter tdnn (model.json)
scenario: paper_case
trace: paper_case_0000.csv
sample_rate_hz: 10
bos:
  - kind: transfer
    start: [0.22, 0.092, 0.378]
    end: [0.22, 0.223, 0.402]
    yaw: 0.0125
    grip_width: 0.08
    grip_counts: 4939
    first_sample: 0
    last_sample: 8
    first_vector: 0
    last_vector: 2
    group: 0
  - kind: approach
    start: [0.22, 0.223, 0.402]
    end: [0.22, 0.223, 0.429]
    yaw: 0.0125
    grip_width: 0.08
    grip_counts: 4939
    first_sample: 9
    last_sample: 14
    first_vector: 3
    last_vector: 4
    group: 0
  - kind: grip
    start: [0.22, 0.223, 0.429]
    end: [0.22, 0.223, 0.429]
    yaw: 0.30000000000000004
    grip_width: 0.018
    grip_counts: 2692
    first_sample: 15
    last_sample: 18
    first_vector: 5
    last_vector: 6
    group: 0
  - kind: depart
    start: [0.22, 0.223, 0.429]
    end: [0.202, 0.255, 0.32]
    yaw: 0.5000000000000001
    grip_counts: 2692
    first_sample: 21
    last_sample: 26
    first_vector: 7
    last_vector: 8
