author: c
notes: "Hand-written spoken-style answers (lower case, no punctuation, fillers, ASR slips like know/no and write/right); labels follow what a careful listener would take from the answer, with off-topic talk and unresolved or contradictory answers marked ask_again and pure uncertainty marked unsure."
items:
  - id: c-001
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "yes"
    meant: [banana_1]
  - id: c-002
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "not the left one"
    meant: [banana_2]
  - id: c-003
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "yeah thats the one"
    meant: [banana_1]
  - id: c-004
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the right of the bowl?"
    about: [banana_2]
    answer: "uh no"
    meant: [banana_1]
  - id: c-005
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the right of the cup?"
    about: [banana_2]
    answer: "nope the other one"
    meant: [banana_1]
  - id: c-006
    category: banana
    candidates: [banana_1, banana_2, banana_3]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "um yes"
    meant: [banana_1]
  - id: c-007
    category: banana
    candidates: [banana_1, banana_2, banana_3]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "no"
    meant: [banana_2, banana_3]
  - id: c-008
    category: banana
    candidates: [banana_1, banana_2, banana_3]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "no the right one"
    meant: [banana_3]
  - id: c-009
    category: banana
    candidates: [banana_1, banana_2, banana_3]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "yes the right one"
    meant: "ask_again"
  - id: c-010
    category: banana
    candidates: [banana_1, banana_2, banana_3]
    names_said: false
    question: "Is the banana to the right of the plate?"
    about: [banana_3]
    answer: "no the left one"
    meant: [banana_1]
  - id: c-011
    category: banana
    candidates: [banana_1, banana_2, banana_3]
    names_said: false
    question: "Is the banana to the right of the plate?"
    about: [banana_3]
    answer: "no its the right one"
    meant: "ask_again"
  - id: c-012
    category: banana
    candidates: [banana_1, banana_2, banana_3]
    names_said: false
    question: "Is it the second banana from your left?"
    about: [banana_2]
    answer: "yep the middle one"
    meant: [banana_2]
  - id: c-013
    category: banana
    candidates: [banana_1, banana_2, banana_3]
    names_said: false
    question: "Is it the second banana from your left?"
    about: [banana_2]
    answer: "no the first one"
    meant: [banana_1]
  - id: c-014
    category: banana
    candidates: [banana_1, banana_2, banana_3]
    names_said: false
    question: "Is it the second banana from your left?"
    about: [banana_2]
    answer: "know its the last one on the right"
    meant: [banana_3]
  - id: c-015
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is it the banana on your left side of the table?"
    about: [banana_1]
    answer: "left"
    meant: [banana_1]
  - id: c-016
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is it the banana on your left side of the table?"
    about: [banana_1]
    answer: "right"
    meant: "ask_again"
  - id: c-017
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is it the banana on your right side of the table?"
    about: [banana_2]
    answer: "right"
    meant: [banana_2]
  - id: c-018
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is it the banana closer to you?"
    about: [banana_1]
    answer: "no the far one"
    meant: [banana_2]
  - id: c-019
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is it the banana closer to you?"
    about: [banana_2]
    answer: "yeah the one closest to me"
    meant: [banana_2]
  - id: c-020
    category: banana
    candidates: [banana_1, banana_2, banana_3]
    names_said: false
    question: "Is it the banana closest to you?"
    about: [banana_3]
    answer: "not the one closer to me"
    meant: [banana_1, banana_2]
  - id: c-021
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Just to be sure, do you mean the banana to the left of the bowl?"
    about: [banana_1]
    answer: "yes thats right"
    meant: [banana_1]
  - id: c-022
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Just to be sure, do you mean the banana to the left of the bowl?"
    about: [banana_1]
    answer: "yeah thats write"
    meant: [banana_1]
  - id: c-023
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "So it is the banana closer to you, right?"
    about: [banana_2]
    answer: "no the other one"
    meant: [banana_1]
  - id: c-024
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "I will take the banana next to the cup. Is that right?"
    about: [banana_1]
    answer: "go ahead"
    meant: [banana_1]
  - id: c-025
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "I will take the banana next to the cup. Is that right?"
    about: [banana_2]
    answer: "wait no not that one"
    meant: [banana_1]
  - id: c-026
    category: banana
    candidates: [banana_1, banana_2]
    names_said: true
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "banana two"
    meant: [banana_2]
  - id: c-027
    category: banana
    candidates: [banana_1, banana_2]
    names_said: true
    question: "Is the banana to the right of the bowl?"
    about: [banana_2]
    answer: "banana two yes"
    meant: [banana_2]
  - id: c-028
    category: banana
    candidates: [banana_1, banana_2]
    names_said: true
    question: "Is the banana to the right of the bowl?"
    about: [banana_2]
    answer: "yes banana one"
    meant: "ask_again"
  - id: c-029
    category: banana
    candidates: [banana_1, banana_2, banana_3]
    names_said: true
    question: "Is the banana in front of the cup?"
    about: [banana_2]
    answer: "banana three"
    meant: [banana_3]
  - id: c-030
    category: banana
    candidates: [banana_1, banana_2, banana_3]
    names_said: false
    question: "Is it one of the two bananas on your left?"
    about: [banana_1, banana_2]
    answer: "yes"
    meant: [banana_1, banana_2]
  - id: c-031
    category: banana
    candidates: [banana_1, banana_2, banana_3]
    names_said: false
    question: "Is it one of the two bananas on your left?"
    about: [banana_1, banana_2]
    answer: "no its the one on the right"
    meant: [banana_3]
  - id: c-032
    category: banana
    candidates: [banana_1, banana_2, banana_3]
    names_said: false
    question: "Is it one of the two bananas on your left?"
    about: [banana_1, banana_2]
    answer: "yeah the left one of those"
    meant: [banana_1]
  - id: c-033
    category: banana
    candidates: [banana_1, banana_2, banana_3]
    names_said: false
    question: "Is the banana behind the bowl?"
    about: [banana_2]
    answer: "i dont know"
    meant: "unsure"
  - id: c-034
    category: banana
    candidates: [banana_1, banana_2, banana_3]
    names_said: false
    question: "Is the banana behind the bowl?"
    about: [banana_2]
    answer: "sorry can you say that again"
    meant: "repeat"
  - id: c-035
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana close to the apple?"
    about: [banana_1]
    answer: "hmm hard to tell from here"
    meant: "unsure"
  - id: c-036
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana close to the apple?"
    about: [banana_1]
    answer: "the apple"
    meant: "ask_again"
  - id: c-037
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "the left one no wait the right one"
    meant: [banana_2]
  - id: c-038
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "the right one no sorry the left one"
    meant: [banana_1]
  - id: c-039
    category: banana
    candidates: [banana_1, banana_2, banana_3]
    names_said: false
    question: "Is it the banana more to your left?"
    about: [banana_1]
    answer: "wrong banana"
    meant: [banana_2, banana_3]
  - id: c-040
    category: banana
    candidates: [banana_1, banana_2, banana_3, banana_4]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_2]
    answer: "uh yeah yeah it is"
    meant: [banana_2]
  - id: c-041
    category: banana
    candidates: [banana_1, banana_2, banana_3, banana_4]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_2]
    answer: "no no not that one"
    meant: [banana_1, banana_3, banana_4]
  - id: c-042
    category: apple
    candidates: [apple_1, apple_2]
    names_said: false
    question: "Is the apple to the left of the bowl?"
    about: [apple_1]
    answer: "yep"
    meant: [apple_1]
  - id: c-043
    category: apple
    candidates: [apple_1, apple_2]
    names_said: false
    question: "Is the apple to the left of the bowl?"
    about: [apple_1]
    answer: "nah"
    meant: [apple_2]
  - id: c-044
    category: apple
    candidates: [apple_1, apple_2]
    names_said: false
    question: "Is the apple to the right of the bowl?"
    about: [apple_2]
    answer: "absolutely not"
    meant: [apple_1]
  - id: c-045
    category: apple
    candidates: [apple_1, apple_2]
    names_said: false
    question: "Is the apple to the right of the bowl?"
    about: [apple_2]
    answer: "you got it"
    meant: [apple_2]
  - id: c-046
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is the apple to the right of the cup?"
    about: [apple_3]
    answer: "spot on"
    meant: [apple_3]
  - id: c-047
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is the apple to the right of the cup?"
    about: [apple_3]
    answer: "i dont think so"
    meant: [apple_1, apple_2]
  - id: c-048
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is the apple in front of the bowl?"
    about: [apple_2]
    answer: "that would be a no"
    meant: [apple_1, apple_3]
  - id: c-049
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is the apple in front of the bowl?"
    about: [apple_1]
    answer: "uh huh"
    meant: [apple_1]
  - id: c-050
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the apple on your left side of the table?"
    about: [apple_1]
    answer: "the one that isnt on the left"
    meant: [apple_2, apple_3]
  - id: c-051
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the apple on your left side of the table?"
    about: [apple_1]
    answer: "anything but the left one"
    meant: [apple_2, apple_3]
  - id: c-052
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the apple on your right side of the table?"
    about: [apple_3]
    answer: "no no the middle one"
    meant: [apple_2]
  - id: c-053
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the apple on your right side of the table?"
    about: [apple_3]
    answer: "yes the middle one"
    meant: "ask_again"
  - id: c-054
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the second apple from your left?"
    about: [apple_2]
    answer: "no the third one"
    meant: [apple_3]
  - id: c-055
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the second apple from your right?"
    about: [apple_2]
    answer: "yes"
    meant: [apple_2]
  - id: c-056
    category: apple
    candidates: [apple_1, apple_2, apple_3, apple_4]
    names_said: false
    question: "Is it the second apple from your right?"
    about: [apple_3]
    answer: "yeah second from the right"
    meant: [apple_3]
  - id: c-057
    category: apple
    candidates: [apple_1, apple_2, apple_3, apple_4]
    names_said: false
    question: "Is it the second apple from your left?"
    about: [apple_2]
    answer: "no its the third from the left"
    meant: [apple_3]
  - id: c-058
    category: apple
    candidates: [apple_1, apple_2, apple_3, apple_4]
    names_said: false
    question: "Is it the second apple from your left?"
    about: [apple_2]
    answer: "no the one on the far right"
    meant: [apple_4]
  - id: c-059
    category: apple
    candidates: [apple_1, apple_2, apple_3, apple_4]
    names_said: false
    question: "Is it one of the two apples on your left?"
    about: [apple_1, apple_2]
    answer: "no one of the two on the right"
    meant: [apple_3, apple_4]
  - id: c-060
    category: apple
    candidates: [apple_1, apple_2, apple_3, apple_4]
    names_said: false
    question: "Is it one of the two apples on your left?"
    about: [apple_1, apple_2]
    answer: "yes the second one from the left"
    meant: [apple_2]
  - id: c-061
    category: apple
    candidates: [apple_1, apple_2, apple_3, apple_4]
    names_said: false
    question: "Is it one of the two apples on your right?"
    about: [apple_3, apple_4]
    answer: "yes the very last one on the right"
    meant: [apple_4]
  - id: c-062
    category: apple
    candidates: [apple_1, apple_2]
    names_said: false
    question: "Is it the apple closer to you?"
    about: [apple_1]
    answer: "yes the near one"
    meant: [apple_1]
  - id: c-063
    category: apple
    candidates: [apple_1, apple_2]
    names_said: false
    question: "Is it the apple farther from you?"
    about: [apple_2]
    answer: "no the closer one"
    meant: [apple_1]
  - id: c-064
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the apple farther from you?"
    about: [apple_1]
    answer: "nope the one near me"
    meant: [apple_2, apple_3]
  - id: c-065
    category: apple
    candidates: [apple_1, apple_2]
    names_said: false
    question: "So it is the apple on your left side of the table, right?"
    about: [apple_1]
    answer: "correct"
    meant: [apple_1]
  - id: c-066
    category: apple
    candidates: [apple_1, apple_2]
    names_said: false
    question: "So it is the apple on your left side of the table, right?"
    about: [apple_1]
    answer: "not quite its the other one"
    meant: [apple_2]
  - id: c-067
    category: apple
    candidates: [apple_1, apple_2]
    names_said: false
    question: "I will take the apple to the right of the bowl. Is that right?"
    about: [apple_2]
    answer: "yes please"
    meant: [apple_2]
  - id: c-068
    category: apple
    candidates: [apple_1, apple_2]
    names_said: false
    question: "I will take the apple to the right of the bowl. Is that right?"
    about: [apple_2]
    answer: "no dont take that one"
    meant: [apple_1]
  - id: c-069
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: true
    question: "Is it the apple on your left side of the table?"
    about: [apple_1]
    answer: "apple two"
    meant: [apple_2]
  - id: c-070
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: true
    question: "Is it the apple on your left side of the table?"
    about: [apple_1]
    answer: "apple one"
    meant: [apple_1]
  - id: c-071
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: true
    question: "Is it the apple more to your right?"
    about: [apple_3]
    answer: "its apple three yeah"
    meant: [apple_3]
  - id: c-072
    category: apple
    candidates: [apple_1, apple_2]
    names_said: false
    question: "Is the apple to the left of the mug?"
    about: [apple_1]
    answer: "maybe"
    meant: "unsure"
  - id: c-073
    category: apple
    candidates: [apple_1, apple_2]
    names_said: false
    question: "Is the apple to the left of the mug?"
    about: [apple_1]
    answer: "what"
    meant: "repeat"
  - id: c-074
    category: apple
    candidates: [apple_1, apple_2]
    names_said: false
    question: "Is the apple to the left of the mug?"
    about: [apple_1]
    answer: "is it lunch time yet"
    meant: "ask_again"
  - id: c-075
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is the apple behind the bowl?"
    about: [apple_3]
    answer: "yes no"
    meant: "ask_again"
  - id: c-076
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is the apple behind the bowl?"
    about: [apple_3]
    answer: "no wait yes"
    meant: [apple_3]
  - id: c-077
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is the apple behind the bowl?"
    about: [apple_3]
    answer: "yes actually no"
    meant: [apple_1, apple_2]
  - id: c-078
    category: apple
    candidates: [apple_1, apple_2]
    names_said: false
    question: "Is it the apple on your left side of the table?"
    about: [apple_1]
    answer: "i think so"
    meant: [apple_1]
  - id: c-079
    category: apple
    candidates: [apple_1, apple_2]
    names_said: false
    question: "Is it the apple on your left side of the table?"
    about: [apple_1]
    answer: "probably not"
    meant: [apple_2]
  - id: c-080
    category: apple
    candidates: [apple_1, apple_2]
    names_said: false
    question: "Is it the apple on your right side of the table?"
    about: [apple_2]
    answer: "the left one i mean the right one or uh i dont know"
    meant: "ask_again"
  - id: c-081
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is the apple close to the banana?"
    about: [apple_2]
    answer: "the banana"
    meant: "ask_again"
  - id: c-082
    category: cup
    candidates: [cup_1, cup_2]
    names_said: false
    question: "Is the cup to the left of the plate?"
    about: [cup_1]
    answer: "yes it is"
    meant: [cup_1]
  - id: c-083
    category: cup
    candidates: [cup_1, cup_2]
    names_said: false
    question: "Is the cup to the left of the plate?"
    about: [cup_1]
    answer: "no it isnt"
    meant: [cup_2]
  - id: c-084
    category: cup
    candidates: [cup_1, cup_2]
    names_said: false
    question: "Is the cup to the right of the plate?"
    about: [cup_2]
    answer: "yeah yeah thats it"
    meant: [cup_2]
  - id: c-085
    category: cup
    candidates: [cup_1, cup_2]
    names_said: false
    question: "Is the cup to the right of the plate?"
    about: [cup_2]
    answer: "no no no"
    meant: [cup_1]
  - id: c-086
    category: cup
    candidates: [cup_1, cup_2, cup_3]
    names_said: false
    question: "Is the cup in front of the bowl?"
    about: [cup_2]
    answer: "correct yes"
    meant: [cup_2]
  - id: c-087
    category: cup
    candidates: [cup_1, cup_2, cup_3]
    names_said: false
    question: "Is the cup in front of the bowl?"
    about: [cup_2]
    answer: "no not that one the other"
    meant: [cup_1, cup_3]
  - id: c-088
    category: cup
    candidates: [cup_1, cup_2, cup_3]
    names_said: false
    question: "Is the cup behind the laptop?"
    about: [cup_1]
    answer: "negative"
    meant: [cup_2, cup_3]
  - id: c-089
    category: cup
    candidates: [cup_1, cup_2, cup_3]
    names_said: false
    question: "Is the cup behind the laptop?"
    about: [cup_1]
    answer: "affirmative"
    meant: [cup_1]
  - id: c-090
    category: cup
    candidates: [cup_1, cup_2, cup_3]
    names_said: false
    question: "Is it the second cup from your left?"
    about: [cup_2]
    answer: "no the first from the left"
    meant: [cup_1]
  - id: c-091
    category: cup
    candidates: [cup_1, cup_2, cup_3]
    names_said: false
    question: "Is it the second cup from your left?"
    about: [cup_2]
    answer: "uh the middle one yeah"
    meant: [cup_2]
  - id: c-092
    category: cup
    candidates: [cup_1, cup_2, cup_3]
    names_said: false
    question: "Is it the cup furthest to your right?"
    about: [cup_3]
    answer: "no the one in the middle"
    meant: [cup_2]
  - id: c-093
    category: cup
    candidates: [cup_1, cup_2, cup_3]
    names_said: false
    question: "Is it the cup furthest to your right?"
    about: [cup_3]
    answer: "yes the right most one"
    meant: [cup_3]
  - id: c-094
    category: cup
    candidates: [cup_1, cup_2]
    names_said: false
    question: "Is it the cup closest to you?"
    about: [cup_1]
    answer: "not the one closest to me the other"
    meant: [cup_2]
  - id: c-095
    category: cup
    candidates: [cup_1, cup_2]
    names_said: false
    question: "Is it the cup closer to you?"
    about: [cup_2]
    answer: "nah the one further away"
    meant: [cup_1]
  - id: c-096
    category: cup
    candidates: [cup_1, cup_2]
    names_said: false
    question: "Just to be sure, do you mean the cup in front of the bowl?"
    about: [cup_1]
    answer: "yup"
    meant: [cup_1]
  - id: c-097
    category: cup
    candidates: [cup_1, cup_2]
    names_said: false
    question: "Just to be sure, do you mean the cup in front of the bowl?"
    about: [cup_1]
    answer: "no i meant the other cup"
    meant: [cup_2]
  - id: c-098
    category: cup
    candidates: [cup_1, cup_2]
    names_said: false
    question: "I will take the cup behind the plate. Is that right?"
    about: [cup_2]
    answer: "thats it"
    meant: [cup_2]
  - id: c-099
    category: cup
    candidates: [cup_1, cup_2]
    names_said: false
    question: "I will take the cup behind the plate. Is that right?"
    about: [cup_2]
    answer: "stop no"
    meant: [cup_1]
  - id: c-100
    category: cup
    candidates: [cup_1, cup_2, cup_3]
    names_said: true
    question: "Is the cup to the left of the bowl?"
    about: [cup_1]
    answer: "cup three"
    meant: [cup_3]
  - id: c-101
    category: cup
    candidates: [cup_1, cup_2, cup_3]
    names_said: true
    question: "Is the cup to the left of the bowl?"
    about: [cup_1]
    answer: "no cup two"
    meant: [cup_2]
  - id: c-102
    category: cup
    candidates: [cup_1, cup_2, cup_3]
    names_said: true
    question: "Is the cup to the right of the bowl?"
    about: [cup_3]
    answer: "cup one no wait cup three"
    meant: [cup_3]
  - id: c-103
    category: cup
    candidates: [cup_1, cup_2]
    names_said: true
    question: "Is it the cup on your left side of the table?"
    about: [cup_1]
    answer: "the second cup"
    meant: [cup_2]
  - id: c-104
    category: cup
    candidates: [cup_1, cup_2, cup_3]
    names_said: false
    question: "Is it one of the two cups on your right?"
    about: [cup_2, cup_3]
    answer: "yes its one of those"
    meant: [cup_2, cup_3]
  - id: c-105
    category: cup
    candidates: [cup_1, cup_2, cup_3]
    names_said: false
    question: "Is it one of the two cups on your right?"
    about: [cup_2, cup_3]
    answer: "no the left one"
    meant: [cup_1]
  - id: c-106
    category: cup
    candidates: [cup_1, cup_2, cup_3]
    names_said: false
    question: "Is it one of the two cups on your right?"
    about: [cup_2, cup_3]
    answer: "yes the one on the left"
    meant: "ask_again"
  - id: c-107
    category: cup
    candidates: [cup_1, cup_2]
    names_said: false
    question: "Is it the cup on your left side of the table?"
    about: [cup_1]
    answer: "could be"
    meant: "unsure"
  - id: c-108
    category: cup
    candidates: [cup_1, cup_2]
    names_said: false
    question: "Is it the cup on your left side of the table?"
    about: [cup_1]
    answer: "come again"
    meant: "repeat"
  - id: c-109
    category: cup
    candidates: [cup_1, cup_2]
    names_said: false
    question: "Is it the cup on your left side of the table?"
    about: [cup_1]
    answer: "i have no idea"
    meant: "unsure"
  - id: c-110
    category: cup
    candidates: [cup_1, cup_2, cup_3]
    names_said: false
    question: "Is it the cup more to your left?"
    about: [cup_1]
    answer: "not left"
    meant: [cup_2, cup_3]
  - id: c-111
    category: cup
    candidates: [cup_1, cup_2]
    names_said: false
    question: "Is the cup close to the bottle?"
    about: [cup_2]
    answer: "the bottle"
    meant: "ask_again"
  - id: c-112
    category: cup
    candidates: [cup_1, cup_2, cup_3, cup_4]
    names_said: false
    question: "Is it the second cup from your right?"
    about: [cup_3]
    answer: "no the one all the way on the right"
    meant: [cup_4]
  - id: c-113
    category: cup
    candidates: [cup_1, cup_2, cup_3, cup_4]
    names_said: false
    question: "Is it one of the two cups on your left?"
    about: [cup_1, cup_2]
    answer: "the leftmost one"
    meant: [cup_1]
  - id: c-114
    category: bowl
    candidates: [bowl_1, bowl_2]
    names_said: false
    question: "Is the bowl to the left of the plate?"
    about: [bowl_1]
    answer: "sure"
    meant: [bowl_1]
  - id: c-115
    category: bowl
    candidates: [bowl_1, bowl_2]
    names_said: false
    question: "Is the bowl to the left of the plate?"
    about: [bowl_1]
    answer: "nope"
    meant: [bowl_2]
  - id: c-116
    category: bowl
    candidates: [bowl_1, bowl_2]
    names_said: false
    question: "Is the bowl to the right of the cup?"
    about: [bowl_2]
    answer: "mhm"
    meant: [bowl_2]
  - id: c-117
    category: bowl
    candidates: [bowl_1, bowl_2]
    names_said: false
    question: "Is the bowl to the right of the cup?"
    about: [bowl_2]
    answer: "no sir"
    meant: [bowl_1]
  - id: c-118
    category: bowl
    candidates: [bowl_1, bowl_2, bowl_3]
    names_said: false
    question: "Is the bowl in front of the box?"
    about: [bowl_2]
    answer: "no way"
    meant: [bowl_1, bowl_3]
  - id: c-119
    category: bowl
    candidates: [bowl_1, bowl_2, bowl_3]
    names_said: false
    question: "Is the bowl in front of the box?"
    about: [bowl_2]
    answer: "definitely"
    meant: [bowl_2]
  - id: c-120
    category: bowl
    candidates: [bowl_1, bowl_2, bowl_3]
    names_said: false
    question: "Is it the bowl on your left side of the table?"
    about: [bowl_1]
    answer: "no the one on the right"
    meant: [bowl_3]
  - id: c-121
    category: bowl
    candidates: [bowl_1, bowl_2, bowl_3]
    names_said: false
    question: "Is it the bowl on your left side of the table?"
    about: [bowl_1]
    answer: "no the one in the middle"
    meant: [bowl_2]
  - id: c-122
    category: bowl
    candidates: [bowl_1, bowl_2, bowl_3]
    names_said: false
    question: "Is it the bowl on your left side of the table?"
    about: [bowl_1]
    answer: "no the left one"
    meant: "ask_again"
  - id: c-123
    category: bowl
    candidates: [bowl_1, bowl_2, bowl_3]
    names_said: false
    question: "Is it the third bowl from your left?"
    about: [bowl_3]
    answer: "yes the last one on the right"
    meant: [bowl_3]
  - id: c-124
    category: bowl
    candidates: [bowl_1, bowl_2, bowl_3]
    names_said: false
    question: "Is it the third bowl from your left?"
    about: [bowl_3]
    answer: "no the second one"
    meant: [bowl_2]
  - id: c-125
    category: bowl
    candidates: [bowl_1, bowl_2, bowl_3, bowl_4]
    names_said: false
    question: "Is it the third bowl from your left?"
    about: [bowl_3]
    answer: "no the fourth"
    meant: [bowl_4]
  - id: c-126
    category: bowl
    candidates: [bowl_1, bowl_2, bowl_3, bowl_4]
    names_said: false
    question: "Is it the bowl more to your right?"
    about: [bowl_4]
    answer: "the write one yes"
    meant: [bowl_4]
  - id: c-127
    category: bowl
    candidates: [bowl_1, bowl_2, bowl_3, bowl_4]
    names_said: false
    question: "Is it the bowl furthest to your left?"
    about: [bowl_1]
    answer: "no the one second from the left"
    meant: [bowl_2]
  - id: c-128
    category: bowl
    candidates: [bowl_1, bowl_2]
    names_said: false
    question: "Is it the bowl closer to you?"
    about: [bowl_1]
    answer: "yes the one nearest me"
    meant: [bowl_1]
  - id: c-129
    category: bowl
    candidates: [bowl_1, bowl_2]
    names_said: false
    question: "Is it the bowl farther from you?"
    about: [bowl_2]
    answer: "no"
    meant: [bowl_1]
  - id: c-130
    category: bowl
    candidates: [bowl_1, bowl_2]
    names_said: false
    question: "So it is the bowl farther from you, right?"
    about: [bowl_1]
    answer: "yes the far one"
    meant: [bowl_1]
  - id: c-131
    category: bowl
    candidates: [bowl_1, bowl_2]
    names_said: false
    question: "I will take the bowl to the left of the cup. Is that right?"
    about: [bowl_1]
    answer: "do it"
    meant: [bowl_1]
  - id: c-132
    category: bowl
    candidates: [bowl_1, bowl_2]
    names_said: false
    question: "I will take the bowl to the left of the cup. Is that right?"
    about: [bowl_1]
    answer: "no the other bowl"
    meant: [bowl_2]
  - id: c-133
    category: bowl
    candidates: [bowl_1, bowl_2, bowl_3]
    names_said: true
    question: "Is the bowl behind the cup?"
    about: [bowl_2]
    answer: "bowl one"
    meant: [bowl_1]
  - id: c-134
    category: bowl
    candidates: [bowl_1, bowl_2, bowl_3]
    names_said: true
    question: "Is the bowl behind the cup?"
    about: [bowl_2]
    answer: "bowl two"
    meant: [bowl_2]
  - id: c-135
    category: bowl
    candidates: [bowl_1, bowl_2, bowl_3]
    names_said: false
    question: "Is it one of the two bowls on your left?"
    about: [bowl_1, bowl_2]
    answer: "no"
    meant: [bowl_3]
  - id: c-136
    category: bowl
    candidates: [bowl_1, bowl_2, bowl_3]
    names_said: false
    question: "Is it one of the two bowls on your left?"
    about: [bowl_1, bowl_2]
    answer: "not the two on the left no"
    meant: [bowl_3]
  - id: c-137
    category: bowl
    candidates: [bowl_1, bowl_2]
    names_said: false
    question: "Is the bowl to the left of the plate?"
    about: [bowl_1]
    answer: "hmm"
    meant: "unsure"
  - id: c-138
    category: bowl
    candidates: [bowl_1, bowl_2]
    names_said: false
    question: "Is the bowl to the left of the plate?"
    about: [bowl_1]
    answer: "sorry i didnt catch that"
    meant: "repeat"
  - id: c-139
    category: bowl
    candidates: [bowl_1, bowl_2]
    names_said: false
    question: "Is the bowl to the left of the plate?"
    about: [bowl_1]
    answer: "yes but the right one"
    meant: "ask_again"
  - id: c-140
    category: bowl
    candidates: [bowl_1, bowl_2, bowl_3]
    names_said: false
    question: "Is the bowl close to the cup?"
    about: [bowl_3]
    answer: "the one on the left no wait the middle one"
    meant: [bowl_2]
  - id: c-141
    category: bowl
    candidates: [bowl_1, bowl_2]
    names_said: false
    question: "Is it the bowl on your right side of the table?"
    about: [bowl_2]
    answer: "i guess so"
    meant: [bowl_2]
  - id: c-142
    category: bowl
    candidates: [bowl_1, bowl_2]
    names_said: false
    question: "Is it the bowl on your right side of the table?"
    about: [bowl_2]
    answer: "not really"
    meant: [bowl_1]
  - id: c-143
    category: bowl
    candidates: [bowl_1, bowl_2, bowl_3]
    names_said: false
    question: "Is the bowl to the right of the box?"
    about: [bowl_3]
    answer: "the cup"
    meant: "ask_again"
  - id: c-144
    category: carrot
    candidates: [carrot_1, carrot_2]
    names_said: false
    question: "Is the carrot to the left of the bowl?"
    about: [carrot_1]
    answer: "yes yes thats it"
    meant: [carrot_1]
  - id: c-145
    category: carrot
    candidates: [carrot_1, carrot_2]
    names_said: false
    question: "Is the carrot to the left of the bowl?"
    about: [carrot_1]
    answer: "uh uh no"
    meant: [carrot_2]
  - id: c-146
    category: carrot
    candidates: [carrot_1, carrot_2]
    names_said: false
    question: "Is the carrot to the right of the bowl?"
    about: [carrot_2]
    answer: "yeah no definitely not"
    meant: [carrot_1]
  - id: c-147
    category: carrot
    candidates: [carrot_1, carrot_2]
    names_said: false
    question: "Is the carrot to the right of the bowl?"
    about: [carrot_2]
    answer: "no doubt about it"
    meant: [carrot_2]
  - id: c-148
    category: carrot
    candidates: [carrot_1, carrot_2, carrot_3]
    names_said: false
    question: "Is the carrot in front of the plate?"
    about: [carrot_1]
    answer: "well yes"
    meant: [carrot_1]
  - id: c-149
    category: carrot
    candidates: [carrot_1, carrot_2, carrot_3]
    names_said: false
    question: "Is the carrot in front of the plate?"
    about: [carrot_1]
    answer: "well no"
    meant: [carrot_2, carrot_3]
  - id: c-150
    category: carrot
    candidates: [carrot_1, carrot_2, carrot_3]
    names_said: false
    question: "Is the carrot behind the plate?"
    about: [carrot_3]
    answer: "not the one on the right"
    meant: [carrot_1, carrot_2]
  - id: c-151
    category: carrot
    candidates: [carrot_1, carrot_2, carrot_3]
    names_said: false
    question: "Is the carrot to the left of the plate?"
    about: [carrot_1]
    answer: "not the one on the right"
    meant: [carrot_1, carrot_2]
  - id: c-152
    category: carrot
    candidates: [carrot_1, carrot_2, carrot_3]
    names_said: false
    question: "Is it the second carrot from your left?"
    about: [carrot_2]
    answer: "not the middle one"
    meant: [carrot_1, carrot_3]
  - id: c-153
    category: carrot
    candidates: [carrot_1, carrot_2, carrot_3]
    names_said: false
    question: "Is it the second carrot from your left?"
    about: [carrot_2]
    answer: "the right one"
    meant: [carrot_3]
  - id: c-154
    category: carrot
    candidates: [carrot_1, carrot_2, carrot_3]
    names_said: false
    question: "Is it the second carrot from your left?"
    about: [carrot_2]
    answer: "the left one"
    meant: [carrot_1]
  - id: c-155
    category: carrot
    candidates: [carrot_1, carrot_2, carrot_3, carrot_4]
    names_said: false
    question: "Is it one of the two carrots on your right?"
    about: [carrot_3, carrot_4]
    answer: "no its one of the left ones"
    meant: [carrot_1, carrot_2]
  - id: c-156
    category: carrot
    candidates: [carrot_1, carrot_2, carrot_3, carrot_4]
    names_said: false
    question: "Is it one of the two carrots on your right?"
    about: [carrot_3, carrot_4]
    answer: "yes the third one"
    meant: [carrot_3]
  - id: c-157
    category: carrot
    candidates: [carrot_1, carrot_2, carrot_3, carrot_4]
    names_said: false
    question: "Is it the second carrot from your right?"
    about: [carrot_3]
    answer: "uh no the first one on the right"
    meant: [carrot_4]
  - id: c-158
    category: carrot
    candidates: [carrot_1, carrot_2]
    names_said: false
    question: "Is it the carrot closer to you?"
    about: [carrot_2]
    answer: "yes closer"
    meant: [carrot_2]
  - id: c-159
    category: carrot
    candidates: [carrot_1, carrot_2]
    names_said: false
    question: "Is it the carrot farther from you?"
    about: [carrot_1]
    answer: "nah its the near one"
    meant: [carrot_2]
  - id: c-160
    category: carrot
    candidates: [carrot_1, carrot_2]
    names_said: false
    question: "Just to be sure, do you mean the carrot on your right side of the table?"
    about: [carrot_2]
    answer: "yes i mean the right one"
    meant: [carrot_2]
  - id: c-161
    category: carrot
    candidates: [carrot_1, carrot_2]
    names_said: false
    question: "Just to be sure, do you mean the carrot on your right side of the table?"
    about: [carrot_2]
    answer: "yes the left one"
    meant: "ask_again"
  - id: c-162
    category: carrot
    candidates: [carrot_1, carrot_2]
    names_said: false
    question: "So it is the carrot to the left of the bowl, right?"
    about: [carrot_1]
    answer: "yeah"
    meant: [carrot_1]
  - id: c-163
    category: carrot
    candidates: [carrot_1, carrot_2]
    names_said: false
    question: "I will take the carrot closest to you. Is that right?"
    about: [carrot_1]
    answer: "yes go for it"
    meant: [carrot_1]
  - id: c-164
    category: carrot
    candidates: [carrot_1, carrot_2, carrot_3]
    names_said: true
    question: "Is it the carrot on your right side of the table?"
    about: [carrot_3]
    answer: "carrot three please"
    meant: [carrot_3]
  - id: c-165
    category: carrot
    candidates: [carrot_1, carrot_2, carrot_3]
    names_said: true
    question: "Is it the carrot on your right side of the table?"
    about: [carrot_3]
    answer: "carrot one"
    meant: [carrot_1]
  - id: c-166
    category: carrot
    candidates: [carrot_1, carrot_2]
    names_said: true
    question: "Is the carrot to the left of the bowl?"
    about: [carrot_1]
    answer: "the first one"
    meant: [carrot_1]
  - id: c-167
    category: carrot
    candidates: [carrot_1, carrot_2]
    names_said: false
    question: "Is the carrot to the left of the bowl?"
    about: [carrot_1]
    answer: "say that again please"
    meant: "repeat"
  - id: c-168
    category: carrot
    candidates: [carrot_1, carrot_2]
    names_said: false
    question: "Is the carrot to the left of the bowl?"
    about: [carrot_1]
    answer: "not sure"
    meant: "unsure"
  - id: c-169
    category: carrot
    candidates: [carrot_1, carrot_2, carrot_3]
    names_said: false
    question: "Is it the carrot on your left side of the table?"
    about: [carrot_1]
    answer: "left no right"
    meant: [carrot_3]
  - id: c-170
    category: carrot
    candidates: [carrot_1, carrot_2, carrot_3]
    names_said: false
    question: "Is it the carrot on your left side of the table?"
    about: [carrot_1]
    answer: "yes"
    meant: [carrot_1]
  - id: c-171
    category: carrot
    candidates: [carrot_1, carrot_2, carrot_3]
    names_said: false
    question: "Is it the carrot more to your left?"
    about: [carrot_1]
    answer: "the other side"
    meant: [carrot_2, carrot_3]
  - id: c-172
    category: carrot
    candidates: [carrot_1, carrot_2]
    names_said: false
    question: "Is the carrot close to the cup?"
    about: [carrot_2]
    answer: "yeah its close to the cup"
    meant: [carrot_2]
  - id: c-173
    category: carrot
    candidates: [carrot_1, carrot_2, carrot_3, carrot_4]
    names_said: false
    question: "Is it the carrot furthest to your right?"
    about: [carrot_4]
    answer: "nope the one just left of it"
    meant: [carrot_3]
  - id: c-174
    category: mug
    candidates: [mug_1, mug_2]
    names_said: false
    question: "Is the mug to the left of the bowl?"
    about: [mug_1]
    answer: "ya"
    meant: [mug_1]
  - id: c-175
    category: mug
    candidates: [mug_1, mug_2]
    names_said: false
    question: "Is the mug to the left of the bowl?"
    about: [mug_1]
    answer: "know"
    meant: [mug_2]
  - id: c-176
    category: mug
    candidates: [mug_1, mug_2]
    names_said: false
    question: "Is the mug to the right of the bowl?"
    about: [mug_2]
    answer: "yes sir"
    meant: [mug_2]
  - id: c-177
    category: mug
    candidates: [mug_1, mug_2]
    names_said: false
    question: "Is the mug to the right of the bowl?"
    about: [mug_2]
    answer: "no maam"
    meant: [mug_1]
  - id: c-178
    category: mug
    candidates: [mug_1, mug_2, mug_3]
    names_said: false
    question: "Is the mug in front of the box?"
    about: [mug_3]
    answer: "exactly"
    meant: [mug_3]
  - id: c-179
    category: mug
    candidates: [mug_1, mug_2, mug_3]
    names_said: false
    question: "Is the mug in front of the box?"
    about: [mug_3]
    answer: "nope not even close"
    meant: [mug_1, mug_2]
  - id: c-180
    category: mug
    candidates: [mug_1, mug_2, mug_3]
    names_said: false
    question: "Is the mug behind the box?"
    about: [mug_1]
    answer: "bingo"
    meant: [mug_1]
  - id: c-181
    category: mug
    candidates: [mug_1, mug_2, mug_3]
    names_said: false
    question: "Is the mug behind the box?"
    about: [mug_1]
    answer: "wrong one"
    meant: [mug_2, mug_3]
  - id: c-182
    category: mug
    candidates: [mug_1, mug_2, mug_3]
    names_said: false
    question: "Is it the mug on your right side of the table?"
    about: [mug_3]
    answer: "not the right one"
    meant: [mug_1, mug_2]
  - id: c-183
    category: mug
    candidates: [mug_1, mug_2, mug_3]
    names_said: false
    question: "Is it the mug on your right side of the table?"
    about: [mug_3]
    answer: "no the left one"
    meant: [mug_1]
  - id: c-184
    category: mug
    candidates: [mug_1, mug_2, mug_3, mug_4]
    names_said: false
    question: "Is it the second mug from your left?"
    about: [mug_2]
    answer: "yes second from the left"
    meant: [mug_2]
  - id: c-185
    category: mug
    candidates: [mug_1, mug_2, mug_3, mug_4]
    names_said: false
    question: "Is it the second mug from your left?"
    about: [mug_2]
    answer: "no second from the right"
    meant: [mug_3]
  - id: c-186
    category: mug
    candidates: [mug_1, mug_2, mug_3, mug_4]
    names_said: false
    question: "Is it the second mug from your left?"
    about: [mug_2]
    answer: "no the first"
    meant: [mug_1]
  - id: c-187
    category: mug
    candidates: [mug_1, mug_2, mug_3, mug_4]
    names_said: false
    question: "Is it one of the two mugs on your left?"
    about: [mug_1, mug_2]
    answer: "no the rightmost"
    meant: [mug_4]
  - id: c-188
    category: mug
    candidates: [mug_1, mug_2, mug_3, mug_4]
    names_said: false
    question: "Is it one of the two mugs on your left?"
    about: [mug_1, mug_2]
    answer: "yes but not the first one"
    meant: [mug_2]
  - id: c-189
    category: mug
    candidates: [mug_1, mug_2]
    names_said: false
    question: "Is it the mug closest to you?"
    about: [mug_1]
    answer: "yes the closest"
    meant: [mug_1]
  - id: c-190
    category: mug
    candidates: [mug_1, mug_2]
    names_said: false
    question: "Is it the mug closer to you?"
    about: [mug_1]
    answer: "not the one closer to me"
    meant: [mug_2]
  - id: c-191
    category: mug
    candidates: [mug_1, mug_2]
    names_said: false
    question: "Just to be sure, do you mean the mug behind the bowl?"
    about: [mug_2]
    answer: "yes exactly"
    meant: [mug_2]
  - id: c-192
    category: mug
    candidates: [mug_1, mug_2]
    names_said: false
    question: "So it is the mug more to your left, right?"
    about: [mug_1]
    answer: "no the right one"
    meant: [mug_2]
  - id: c-193
    category: mug
    candidates: [mug_1, mug_2]
    names_said: false
    question: "I will take the mug close to the bottle. Is that right?"
    about: [mug_2]
    answer: "yeah take it"
    meant: [mug_2]
  - id: c-194
    category: mug
    candidates: [mug_1, mug_2]
    names_said: false
    question: "I will take the mug close to the bottle. Is that right?"
    about: [mug_2]
    answer: "no dont"
    meant: [mug_1]
  - id: c-195
    category: mug
    candidates: [mug_1, mug_2, mug_3]
    names_said: true
    question: "Is the mug to the left of the bowl?"
    about: [mug_1]
    answer: "mug two"
    meant: [mug_2]
  - id: c-196
    category: mug
    candidates: [mug_1, mug_2, mug_3]
    names_said: true
    question: "Is the mug to the left of the bowl?"
    about: [mug_1]
    answer: "mug one"
    meant: [mug_1]
  - id: c-197
    category: mug
    candidates: [mug_1, mug_2, mug_3]
    names_said: true
    question: "Is the mug close to the bottle?"
    about: [mug_3]
    answer: "its the mug two"
    meant: [mug_2]
  - id: c-198
    category: mug
    candidates: [mug_1, mug_2]
    names_said: false
    question: "Is it the mug on your left side of the table?"
    about: [mug_1]
    answer: "pardon"
    meant: "repeat"
  - id: c-199
    category: mug
    candidates: [mug_1, mug_2]
    names_said: false
    question: "Is it the mug on your left side of the table?"
    about: [mug_1]
    answer: "uh let me think"
    meant: "unsure"
  - id: c-200
    category: mug
    candidates: [mug_1, mug_2]
    names_said: false
    question: "Is it the mug on your left side of the table?"
    about: [mug_1]
    answer: "the bottle"
    meant: "ask_again"
  - id: c-201
    category: mug
    candidates: [mug_1, mug_2, mug_3]
    names_said: false
    question: "Is the mug to the right of the box?"
    about: [mug_3]
    answer: "the middle one sorry the right one"
    meant: [mug_3]
  - id: c-202
    category: mug
    candidates: [mug_1, mug_2, mug_3]
    names_said: false
    question: "Is the mug to the right of the box?"
    about: [mug_3]
    answer: "yes the left"
    meant: "ask_again"
  - id: c-203
    category: mug
    candidates: [mug_1, mug_2]
    names_said: false
    question: "Is it the mug on your right side of the table?"
    about: [mug_2]
    answer: "i suppose so"
    meant: [mug_2]
  - id: c-204
    category: orange
    candidates: [orange_1, orange_2]
    names_said: false
    question: "Is the orange to the left of the bowl?"
    about: [orange_1]
    answer: "yes that one"
    meant: [orange_1]
  - id: c-205
    category: orange
    candidates: [orange_1, orange_2]
    names_said: false
    question: "Is the orange to the left of the bowl?"
    about: [orange_1]
    answer: "no that one is wrong"
    meant: [orange_2]
  - id: c-206
    category: orange
    candidates: [orange_1, orange_2]
    names_said: false
    question: "Is the orange to the right of the bowl?"
    about: [orange_2]
    answer: "correct thats right"
    meant: [orange_2]
  - id: c-207
    category: orange
    candidates: [orange_1, orange_2]
    names_said: false
    question: "Is the orange to the right of the bowl?"
    about: [orange_2]
    answer: "no its to the left"
    meant: [orange_1]
  - id: c-208
    category: orange
    candidates: [orange_1, orange_2, orange_3]
    names_said: false
    question: "Is the orange in front of the cup?"
    about: [orange_2]
    answer: "yess"
    meant: [orange_2]
  - id: c-209
    category: orange
    candidates: [orange_1, orange_2, orange_3]
    names_said: false
    question: "Is the orange in front of the cup?"
    about: [orange_2]
    answer: "noo"
    meant: [orange_1, orange_3]
  - id: c-210
    category: orange
    candidates: [orange_1, orange_2, orange_3]
    names_said: false
    question: "Is it the orange on your left side of the table?"
    about: [orange_1]
    answer: "nope the two on the right"
    meant: [orange_2, orange_3]
  - id: c-211
    category: orange
    candidates: [orange_1, orange_2, orange_3]
    names_said: false
    question: "Is it the orange on your left side of the table?"
    about: [orange_1]
    answer: "the leftmost one"
    meant: [orange_1]
  - id: c-212
    category: orange
    candidates: [orange_1, orange_2, orange_3]
    names_said: false
    question: "Is it the second orange from your left?"
    about: [orange_2]
    answer: "no the last one"
    meant: [orange_3]
  - id: c-213
    category: orange
    candidates: [orange_1, orange_2, orange_3]
    names_said: false
    question: "Is it the second orange from your left?"
    about: [orange_2]
    answer: "the second yes"
    meant: [orange_2]
  - id: c-214
    category: orange
    candidates: [orange_1, orange_2, orange_3]
    names_said: false
    question: "Is it the third orange from your right?"
    about: [orange_1]
    answer: "yes the first on the left"
    meant: [orange_1]
  - id: c-215
    category: orange
    candidates: [orange_1, orange_2, orange_3, orange_4]
    names_said: false
    question: "Is it the third orange from your right?"
    about: [orange_2]
    answer: "no third from the left"
    meant: [orange_3]
  - id: c-216
    category: orange
    candidates: [orange_1, orange_2, orange_3, orange_4]
    names_said: false
    question: "Is it one of the two oranges on your right?"
    about: [orange_3, orange_4]
    answer: "no"
    meant: [orange_1, orange_2]
  - id: c-217
    category: orange
    candidates: [orange_1, orange_2, orange_3, orange_4]
    names_said: false
    question: "Is it one of the two oranges on your right?"
    about: [orange_3, orange_4]
    answer: "yes the one on the far right"
    meant: [orange_4]
  - id: c-218
    category: orange
    candidates: [orange_1, orange_2]
    names_said: false
    question: "Is it the orange farther from you?"
    about: [orange_1]
    answer: "yes the one farther away"
    meant: [orange_1]
  - id: c-219
    category: orange
    candidates: [orange_1, orange_2]
    names_said: false
    question: "Is it the orange closer to you?"
    about: [orange_2]
    answer: "not the near one"
    meant: [orange_1]
  - id: c-220
    category: orange
    candidates: [orange_1, orange_2]
    names_said: false
    question: "Just to be sure, do you mean the orange close to the apple?"
    about: [orange_1]
    answer: "yeah pretty sure"
    meant: [orange_1]
  - id: c-221
    category: orange
    candidates: [orange_1, orange_2]
    names_said: false
    question: "So it is the orange to the right of the cup, right?"
    about: [orange_2]
    answer: "nah the left one"
    meant: [orange_1]
  - id: c-222
    category: orange
    candidates: [orange_1, orange_2]
    names_said: false
    question: "I will take the orange in front of the bowl. Is that right?"
    about: [orange_1]
    answer: "thats the one"
    meant: [orange_1]
  - id: c-223
    category: orange
    candidates: [orange_1, orange_2, orange_3]
    names_said: true
    question: "Is it the orange on your left side of the table?"
    about: [orange_1]
    answer: "orange two"
    meant: [orange_2]
  - id: c-224
    category: orange
    candidates: [orange_1, orange_2, orange_3]
    names_said: true
    question: "Is it the orange on your left side of the table?"
    about: [orange_1]
    answer: "the orange three"
    meant: [orange_3]
  - id: c-225
    category: orange
    candidates: [orange_1, orange_2, orange_3, orange_4]
    names_said: true
    question: "Is it the orange on your right side of the table?"
    about: [orange_4]
    answer: "orange four yeah"
    meant: [orange_4]
  - id: c-226
    category: orange
    candidates: [orange_1, orange_2]
    names_said: false
    question: "Is the orange to the left of the bowl?"
    about: [orange_1]
    answer: "i cant really tell"
    meant: "unsure"
  - id: c-227
    category: orange
    candidates: [orange_1, orange_2]
    names_said: false
    question: "Is the orange to the left of the bowl?"
    about: [orange_1]
    answer: "can you repeat the question"
    meant: "repeat"
  - id: c-228
    category: orange
    candidates: [orange_1, orange_2]
    names_said: false
    question: "Is the orange to the left of the bowl?"
    about: [orange_1]
    answer: "can you also make me a coffee"
    meant: "ask_again"
  - id: c-229
    category: orange
    candidates: [orange_1, orange_2, orange_3]
    names_said: false
    question: "Is the orange behind the box?"
    about: [orange_3]
    answer: "no yes"
    meant: "ask_again"
  - id: c-230
    category: orange
    candidates: [orange_1, orange_2, orange_3]
    names_said: false
    question: "Is the orange behind the box?"
    about: [orange_3]
    answer: "yes no wait its the middle one"
    meant: [orange_2]
  - id: c-231
    category: orange
    candidates: [orange_1, orange_2]
    names_said: false
    question: "Is it the orange on your right side of the table?"
    about: [orange_2]
    answer: "yes and no"
    meant: "ask_again"
  - id: c-232
    category: orange
    candidates: [orange_1, orange_2]
    names_said: false
    question: "Is it the orange on your right side of the table?"
    about: [orange_2]
    answer: "probably"
    meant: [orange_2]
  - id: c-233
    category: orange
    candidates: [orange_1, orange_2, orange_3]
    names_said: false
    question: "Is the orange close to the plate?"
    about: [orange_2]
    answer: "the apple"
    meant: "ask_again"
  - id: c-234
    category: bottle
    candidates: [bottle_1, bottle_2]
    names_said: false
    question: "Is the bottle to the left of the box?"
    about: [bottle_1]
    answer: "yes the left one"
    meant: [bottle_1]
  - id: c-235
    category: bottle
    candidates: [bottle_1, bottle_2]
    names_said: false
    question: "Is the bottle to the left of the box?"
    about: [bottle_1]
    answer: "no the left one"
    meant: "ask_again"
  - id: c-236
    category: bottle
    candidates: [bottle_1, bottle_2]
    names_said: false
    question: "Is the bottle to the right of the box?"
    about: [bottle_2]
    answer: "uh yeah"
    meant: [bottle_2]
  - id: c-237
    category: bottle
    candidates: [bottle_1, bottle_2]
    names_said: false
    question: "Is the bottle to the right of the box?"
    about: [bottle_2]
    answer: "um no"
    meant: [bottle_1]
  - id: c-238
    category: bottle
    candidates: [bottle_1, bottle_2, bottle_3]
    names_said: false
    question: "Is the bottle in front of the box?"
    about: [bottle_1]
    answer: "no not the left one"
    meant: [bottle_2, bottle_3]
  - id: c-239
    category: bottle
    candidates: [bottle_1, bottle_2, bottle_3]
    names_said: false
    question: "Is the bottle in front of the box?"
    about: [bottle_1]
    answer: "not left not middle"
    meant: [bottle_3]
  - id: c-240
    category: bottle
    candidates: [bottle_1, bottle_2, bottle_3]
    names_said: false
    question: "Is it the bottle on your right side of the table?"
    about: [bottle_3]
    answer: "no its not on my right"
    meant: [bottle_1, bottle_2]
  - id: c-241
    category: bottle
    candidates: [bottle_1, bottle_2, bottle_3]
    names_said: false
    question: "Is it the bottle on your right side of the table?"
    about: [bottle_3]
    answer: "on my right yeah"
    meant: [bottle_3]
  - id: c-242
    category: bottle
    candidates: [bottle_1, bottle_2, bottle_3]
    names_said: false
    question: "Is it the second bottle from your left?"
    about: [bottle_2]
    answer: "no the one on the left end"
    meant: [bottle_1]
  - id: c-243
    category: bottle
    candidates: [bottle_1, bottle_2, bottle_3, bottle_4]
    names_said: false
    question: "Is it one of the two bottles on your left?"
    about: [bottle_1, bottle_2]
    answer: "yes the left one of the two"
    meant: [bottle_1]
  - id: c-244
    category: bottle
    candidates: [bottle_1, bottle_2]
    names_said: false
    question: "Is it the bottle closest to you?"
    about: [bottle_2]
    answer: "yes closest to me"
    meant: [bottle_2]
  - id: c-245
    category: bottle
    candidates: [bottle_1, bottle_2]
    names_said: false
    question: "Is it the bottle farther from you?"
    about: [bottle_1]
    answer: "nope the closer one"
    meant: [bottle_2]
  - id: c-246
    category: bottle
    candidates: [bottle_1, bottle_2]
    names_said: false
    question: "Just to be sure, do you mean the bottle to the right of the box?"
    about: [bottle_2]
    answer: "uh huh yeah"
    meant: [bottle_2]
  - id: c-247
    category: bottle
    candidates: [bottle_1, bottle_2]
    names_said: false
    question: "So it is the bottle behind the cup, right?"
    about: [bottle_1]
    answer: "no not that one"
    meant: [bottle_2]
  - id: c-248
    category: bottle
    candidates: [bottle_1, bottle_2]
    names_said: false
    question: "I will take the bottle on your left side of the table. Is that right?"
    about: [bottle_1]
    answer: "yes that one please"
    meant: [bottle_1]
  - id: c-249
    category: bottle
    candidates: [bottle_1, bottle_2]
    names_said: false
    question: "I will take the bottle on your left side of the table. Is that right?"
    about: [bottle_1]
    answer: "no the one on my right"
    meant: [bottle_2]
  - id: c-250
    category: bottle
    candidates: [bottle_1, bottle_2, bottle_3]
    names_said: true
    question: "Is the bottle to the left of the box?"
    about: [bottle_1]
    answer: "bottle two"
    meant: [bottle_2]
  - id: c-251
    category: bottle
    candidates: [bottle_1, bottle_2, bottle_3]
    names_said: true
    question: "Is the bottle to the left of the box?"
    about: [bottle_1]
    answer: "bottle one yes"
    meant: [bottle_1]
  - id: c-252
    category: bottle
    candidates: [bottle_1, bottle_2]
    names_said: false
    question: "Is the bottle to the left of the box?"
    about: [bottle_1]
    answer: "what did you say"
    meant: "repeat"
  - id: c-253
    category: bottle
    candidates: [bottle_1, bottle_2]
    names_said: false
    question: "Is the bottle to the left of the box?"
    about: [bottle_1]
    answer: "honestly im not sure"
    meant: "unsure"
  - id: c-254
    category: bottle
    candidates: [bottle_1, bottle_2]
    names_said: false
    question: "Is the bottle to the left of the box?"
    about: [bottle_1]
    answer: "hold on my phone is ringing"
    meant: "ask_again"
  - id: c-255
    category: bottle
    candidates: [bottle_1, bottle_2]
    names_said: false
    question: "Is it the bottle on your right side of the table?"
    about: [bottle_2]
    answer: "the one on your left"
    meant: "ask_again"
  - id: c-256
    category: bottle
    candidates: [bottle_1, bottle_2, bottle_3]
    names_said: false
    question: "Is it the bottle more to your left?"
    about: [bottle_1]
    answer: "nah the middle one"
    meant: [bottle_2]
  - id: c-257
    category: box
    candidates: [box_1, box_2]
    names_said: false
    question: "Is the box to the left of the bottle?"
    about: [box_1]
    answer: "yes indeed"
    meant: [box_1]
  - id: c-258
    category: box
    candidates: [box_1, box_2]
    names_said: false
    question: "Is the box to the left of the bottle?"
    about: [box_1]
    answer: "nope wrong box"
    meant: [box_2]
  - id: c-259
    category: box
    candidates: [box_1, box_2]
    names_said: false
    question: "Is the box to the right of the bottle?"
    about: [box_2]
    answer: "yeah you got it"
    meant: [box_2]
  - id: c-260
    category: box
    candidates: [box_1, box_2]
    names_said: false
    question: "Is the box to the right of the bottle?"
    about: [box_2]
    answer: "negative on that"
    meant: [box_1]
  - id: c-261
    category: box
    candidates: [box_1, box_2, box_3]
    names_said: false
    question: "Is the box in front of the bowl?"
    about: [box_2]
    answer: "uh um yes"
    meant: [box_2]
  - id: c-262
    category: box
    candidates: [box_1, box_2, box_3]
    names_said: false
    question: "Is it the box on your left side of the table?"
    about: [box_1]
    answer: "the one that is not on the left"
    meant: [box_2, box_3]
  - id: c-263
    category: box
    candidates: [box_1, box_2, box_3]
    names_said: false
    question: "Is it the second box from your left?"
    about: [box_2]
    answer: "the one on the right"
    meant: [box_3]
  - id: c-264
    category: box
    candidates: [box_1, box_2, box_3]
    names_said: false
    question: "Is it the second box from your left?"
    about: [box_2]
    answer: "the middle one no the left one"
    meant: [box_1]
  - id: c-265
    category: box
    candidates: [box_1, box_2, box_3, box_4]
    names_said: false
    question: "Is it the second box from your left?"
    about: [box_2]
    answer: "no third one"
    meant: [box_3]
  - id: c-266
    category: box
    candidates: [box_1, box_2, box_3, box_4]
    names_said: false
    question: "Is it one of the two boxes on your right?"
    about: [box_3, box_4]
    answer: "not the right ones"
    meant: [box_1, box_2]
  - id: c-267
    category: box
    candidates: [box_1, box_2, box_3, box_4]
    names_said: false
    question: "Is it one of the two boxes on your right?"
    about: [box_3, box_4]
    answer: "yes second from the right"
    meant: [box_3]
  - id: c-268
    category: box
    candidates: [box_1, box_2]
    names_said: false
    question: "Is it the box closer to you?"
    about: [box_1]
    answer: "yes nearer"
    meant: [box_1]
  - id: c-269
    category: box
    candidates: [box_1, box_2]
    names_said: false
    question: "Is it the box farther from you?"
    about: [box_2]
    answer: "no the near one"
    meant: [box_1]
  - id: c-270
    category: box
    candidates: [box_1, box_2]
    names_said: false
    question: "Just to be sure, do you mean the box behind the bottle?"
    about: [box_1]
    answer: "yes definitely"
    meant: [box_1]
  - id: c-271
    category: box
    candidates: [box_1, box_2]
    names_said: false
    question: "So it is the box on your right side of the table, right?"
    about: [box_2]
    answer: "right"
    meant: [box_2]
  - id: c-272
    category: box
    candidates: [box_1, box_2]
    names_said: false
    question: "I will take the box to the left of the bowl. Is that right?"
    about: [box_1]
    answer: "okay"
    meant: [box_1]
  - id: c-273
    category: box
    candidates: [box_1, box_2, box_3]
    names_said: true
    question: "Is it the box on your right side of the table?"
    about: [box_3]
    answer: "box two"
    meant: [box_2]
  - id: c-274
    category: box
    candidates: [box_1, box_2, box_3]
    names_said: true
    question: "Is it the box on your right side of the table?"
    about: [box_3]
    answer: "the box one"
    meant: [box_1]
  - id: c-275
    category: box
    candidates: [box_1, box_2]
    names_said: false
    question: "Is it the box on your left side of the table?"
    about: [box_1]
    answer: "sorry what"
    meant: "repeat"
  - id: c-276
    category: box
    candidates: [box_1, box_2]
    names_said: false
    question: "Is it the box on your left side of the table?"
    about: [box_1]
    answer: "no clue"
    meant: "unsure"
  - id: c-277
    category: box
    candidates: [box_1, box_2]
    names_said: false
    question: "Is it the box on your left side of the table?"
    about: [box_1]
    answer: "the left one wait no the right one wait left"
    meant: [box_1]
  - id: c-278
    category: box
    candidates: [box_1, box_2]
    names_said: false
    question: "Is it the box on your left side of the table?"
    about: [box_1]
    answer: "left i mean right no hmm"
    meant: "ask_again"
  - id: c-279
    category: box
    candidates: [box_1, box_2, box_3]
    names_said: false
    question: "Is the box close to the bottle?"
    about: [box_3]
    answer: "yes the right one"
    meant: [box_3]
  - id: c-280
    category: box
    candidates: [box_1, box_2, box_3]
    names_said: false
    question: "Is the box close to the bottle?"
    about: [box_3]
    answer: "the banana"
    meant: "ask_again"
