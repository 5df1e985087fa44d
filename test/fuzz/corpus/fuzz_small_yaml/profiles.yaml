# proxnav activity profiles: sigma in metres (NOT the reference's var; sigma = var / 2),
# angles in radians relative to the person's heading (0 = in front, pi = behind, +pi/2 = left).
# A profile named like a built-in overrides only the keys it gives; new names start from
# "default" (0.45 / 0.45 / 0.6).
profiles:
  cooking:                     # paper Fig. 2: wide to the sides (the counter), short front/back
    sigma_front: 0.5
    sigma_side: 1.5
    sigma_rear: 0.5
  running:                     # paper Fig. 2: long in front
    sigma_front: 2.0
    sigma_side: 0.7
    sigma_rear: 0.7
  standing:
    sigma_front: 0.8
    sigma_side: 1.0
    sigma_rear: 1.0
  bathroom:                    # heading unknown: circular with the largest sigma
    sigma_front: 2.5
    sigma_side: 2.5
    sigma_rear: 2.5
    heading_known: false
  approaching:                 # reference YAML var 0.8 / 1.0 / 1.0
    sigma_front: 0.4
    sigma_side: 0.5
    sigma_rear: 0.5
    cooperation_zones:
      - {direction: 0.0, width: 0.7853}
  reading:                     # a new activity
    sigma_front: 0.6
    sigma_side: 0.8
    sigma_rear: 0.6
    max_radius: 1.2
    cooperation_zones: []
