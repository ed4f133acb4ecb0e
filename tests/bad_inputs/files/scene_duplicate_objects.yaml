objects:
  - {category: banana, position: [0.4, 0.0]}
objects:
  - {category: apple, position: [0.4, 0.2]}
