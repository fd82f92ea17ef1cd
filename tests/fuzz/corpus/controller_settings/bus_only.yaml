period_ms: 10
arm: bus_only
home_deg: [0, -90, 180, 0, 60, 0]
control_law: { gain: 0.5 }
