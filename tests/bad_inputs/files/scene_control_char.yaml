objects:
  - {category: banana, position: [0.4, 0.0]}
