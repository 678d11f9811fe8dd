# a lone comma: yaml-cpp 0.7 LoadAll spun on it, adding null documents | expect: YAML syntax error: unexpected ',' | line: 2
,
