objects:
  - {category: bananna, position: [0.4, 0.0]}
