# REMUS 100 with its own propeller, rudder and stern planes (Prestero 2001 limits), starting at
# rest 5 m deep. Include it and override what differs:
#   include: base/remus100_underactuated.yaml
vehicle:
  model: remus100
  actuation:
    kind: underactuated
    thrust: {min: 0, max: 9, rate: 0}         # N
    rudder: {min: -0.2374, max: 0.2374}       # rad, +-13.6 deg
    stern: {min: -0.2374, max: 0.2374}        # rad
    propeller_torque: true
  initial: {x: 0, y: 0, z: 5, u: 0}
physics:
  rate: 200
  output_rate: 20
controller:
  period: 0.1
