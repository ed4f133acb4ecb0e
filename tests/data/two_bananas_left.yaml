# Two bananas, a bowl, an apple; the person means the banana on their left (the robot's -y side).
objects:
  - {category: banana, position: [0.40, -0.12], yaw: 30, intended: true}
  - {category: banana, position: [0.45, 0.10], yaw: -20}
  - {category: bowl,   position: [0.52, 0.28]}
  - {category: apple,  position: [0.33, 0.05]}
user: {position: [1.2, 0.0]}
