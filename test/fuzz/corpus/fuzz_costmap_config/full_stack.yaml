plugins: [static_layer, obstacle_layer, people_filter, inflation_layer, social_layer]
static_layer: {plugin: static}
obstacle_layer: {plugin: obstacle, raytrace_max_range: 6.0, obstacle_max_range: 5.5}
people_filter: {plugin: people_filter, filter_radius: 0.45}
inflation_layer: {plugin: inflation, inflation_radius: 0.55, cost_scaling_factor: 3.0}
social_layer: {plugin: social, intimate_radius: 0.45, personal_radius: 1.2, speed_adaptive: true}
