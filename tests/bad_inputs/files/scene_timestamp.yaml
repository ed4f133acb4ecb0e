objects:
  - {category: banana, position: [0.4, 0.0], yaw: 2001-12-14}
