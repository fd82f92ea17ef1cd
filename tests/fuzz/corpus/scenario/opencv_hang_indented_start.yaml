%YAML:1.
 -}
!  -
