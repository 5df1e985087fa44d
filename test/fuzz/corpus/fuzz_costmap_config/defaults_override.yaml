inflation_layer: {inflation_radius: 1.0, cost_scaling_factor: 10.0}
social_layer: {intimate_cost: 252, enabled: true}
obstacle_layer: {enabled: false}
