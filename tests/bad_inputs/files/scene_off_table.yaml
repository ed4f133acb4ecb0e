objects:
  - {category: banana, position: [1.5, 0.0]}
