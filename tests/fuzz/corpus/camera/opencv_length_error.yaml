%YAML:1.0
a:
 f:2
 :