# Two steps, each ambiguous: two bananas (the banana into the bowl), two apples (then the apple into the cup).
objects:
  - {category: banana, position: [0.40, -0.02], yaw: 30}
  - {category: banana, position: [0.45, 0.14], yaw: -20, intended: true}
  - {category: bowl,   position: [0.50, 0.32]}
  - {category: apple,  position: [0.32, -0.18]}
  - {category: apple,  position: [0.42, -0.30], intended: true}
  - {category: cup,    position: [0.55, -0.16]}
user: {position: [1.2, 0.0]}
