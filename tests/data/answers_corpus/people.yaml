# A small answer corpus in the format of data/answers/corpus/*.yaml, for the simulated person's tests.
author: tests
items:
  - id: t-001
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "yeah, that's it"
    meant: [banana_1]
  - id: t-002
    category: cup
    candidates: [cup_1, cup_2, cup_3]
    names_said: false
    question: "Is it the cup more to your right?"
    about: [cup_3]
    answer: "nope"
    meant: [cup_1, cup_2]
  - id: t-003
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "not the left banana"
    meant: [banana_2]
  - id: t-004
    category: apple
    candidates: [apple_1, apple_2]
    names_said: false
    question: "Is the apple behind the cup?"
    about: [apple_2]
    answer: "no, I want the left one"
    meant: [apple_1]
  - id: t-005
    category: mug
    candidates: [mug_1, mug_2]
    names_said: false
    question: "Is it the mug closer to you?"
    about: [mug_1]
    answer: "hmm, hard to say"
    meant: unsure
  - id: t-006
    category: mug
    candidates: [mug_1, mug_2]
    names_said: false
    question: "Is it the mug closer to you?"
    about: [mug_1]
    answer: "the one near the plate"
    meant: [mug_2]
  - id: t-007
    category: box
    candidates: [box_1, box_2]
    names_said: true
    question: "Is it box one?"
    about: [box_1]
    answer: "box two"
    meant: [box_2]
  - id: t-008
    category: box
    candidates: [box_1, box_2]
    names_said: false
    question: "Is the box close to the cup?"
    about: [box_1]
    answer: "can you say that again"
    meant: repeat
