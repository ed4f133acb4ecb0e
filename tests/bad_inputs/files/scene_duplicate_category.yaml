objects:
  - {category: banana, category: apple, position: [0.4, 0.0]}
