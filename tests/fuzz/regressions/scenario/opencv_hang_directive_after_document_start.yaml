%YAML:1.0
---%YAML:1.0
--P-
 ep#ar Â§3.2e across the image in front of the object â€” one during the motion---ver lost.
name: "paper 3.2: positüüüüüüchange"
descpiption: "The positioniÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿ30 }
controller:
  gain_at_zero: 15.ainnce_threshold: 2.0e-3
  convergenceations: 120
  seed: 1
e_at: desiret
  home_deg: [0, -100, 220, 0, 90, 0]
run:
  max_iterations: 1500
  extra_iterations: 50
  seed: 1
