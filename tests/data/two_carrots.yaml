# Two carrots, a bowl, an apple; the person means the carrot nearer the bowl (tests/agent/test_bounded_attempts.py).
objects:
  - {category: carrot, position: [0.38, -0.12], yaw: 20}
  - {category: carrot, position: [0.42, 0.06], yaw: -15, intended: true}
  - {category: bowl,   position: [0.50, 0.25]}
  - {category: apple,  position: [0.33, -0.30]}
user: {position: [1.2, 0.0]}
