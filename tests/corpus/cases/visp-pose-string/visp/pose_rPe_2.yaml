rows: 6
cols: 1
data:
  - [0.1]
  - [abc]
  - [0.1]
  - [0]
  - [0]
  - [0]
