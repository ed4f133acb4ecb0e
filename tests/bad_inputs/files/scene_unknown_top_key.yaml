objects:
  - {category: banana, position: [0.40, -0.10], yaw: 30}
  - {category: banana, position: [0.45, 0.12], yaw: -20, intended: true}
  - {category: bowl,   position: [0.50, 0.25]}
user: {position: [1.2, 0.0]}
lighting: dim
