rows: 6
cols: 1
data:
  - [0.1]
  - [.nan]
  - [0.1]
  - [0]
  - [0]
  - [0]
