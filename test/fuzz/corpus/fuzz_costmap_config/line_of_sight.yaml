social_layer: {plugin: social, intimate_radius: 0.4, line_of_sight: true}
