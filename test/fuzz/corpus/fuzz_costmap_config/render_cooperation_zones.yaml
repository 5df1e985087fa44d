plugins:
- social_layer
social_layer:
  plugin: social
