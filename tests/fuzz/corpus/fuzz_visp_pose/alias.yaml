a: &a [1, 2]
b: &b [*a, *a]
data: [*b, *b]
