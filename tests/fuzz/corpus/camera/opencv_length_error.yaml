%YAML:1.0
 f:2
 :