author: a
notes: "Written by the engineer who wrote the parser, before tuning it, as people answer a robot by keyboard or voice: plain and varied yes/no, hedges, negated picks, contradictions, self-corrections, ordinals and names; the parser was tuned only on this file."
items:
  - id: a-001
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "yes"
    meant: [banana_1]
  - id: a-002
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "Yes."
    meant: [banana_1]
  - id: a-003
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "yeah"
    meant: [banana_1]
  - id: a-004
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "Yeah, that's the one."
    meant: [banana_1]
  - id: a-005
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "yep"
    meant: [banana_1]
  - id: a-006
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "yup!"
    meant: [banana_1]
  - id: a-007
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "correct"
    meant: [banana_1]
  - id: a-008
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "that's right"
    meant: [banana_1]
  - id: a-009
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "right"
    meant: [banana_1]
  - id: a-010
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "yes, that one"
    meant: [banana_1]
  - id: a-011
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "you got it"
    meant: [banana_1]
  - id: a-012
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "that's the one"
    meant: [banana_1]
  - id: a-013
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "yes it is"
    meant: [banana_1]
  - id: a-014
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "sure"
    meant: [banana_1]
  - id: a-015
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "of course"
    meant: [banana_1]
  - id: a-016
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "absolutely"
    meant: [banana_1]
  - id: a-017
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "definitely"
    meant: [banana_1]
  - id: a-018
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "exactly"
    meant: [banana_1]
  - id: a-019
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "I think so"
    meant: [banana_1]
  - id: a-020
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "I think so, yes"
    meant: [banana_1]
  - id: a-021
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "i believe so"
    meant: [banana_1]
  - id: a-022
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "probably, yes"
    meant: [banana_1]
  - id: a-023
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "uh huh"
    meant: [banana_1]
  - id: a-024
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "mhm"
    meant: [banana_1]
  - id: a-025
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "yes please"
    meant: [banana_1]
  - id: a-026
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "yeah that one"
    meant: [banana_1]
  - id: a-027
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "yes the left one"
    meant: [banana_1]
  - id: a-028
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "yes, the one on the left"
    meant: [banana_1]
  - id: a-029
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "spot on"
    meant: [banana_1]
  - id: a-030
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "bingo"
    meant: [banana_1]
  - id: a-031
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "yes sir"
    meant: [banana_1]
  - id: a-032
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "that's it"
    meant: [banana_1]
  - id: a-033
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "affirmative"
    meant: [banana_1]
  - id: a-034
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "ok yes"
    meant: [banana_1]
  - id: a-035
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "Yes, exactly."
    meant: [banana_1]
  - id: a-036
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "yea"
    meant: [banana_1]
  - id: a-037
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "yess"
    meant: [banana_1]
  - id: a-038
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "yes!!"
    meant: [banana_1]
  - id: a-039
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "no"
    meant: [banana_2]
  - id: a-040
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "No."
    meant: [banana_2]
  - id: a-041
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "nope"
    meant: [banana_2]
  - id: a-042
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "nah"
    meant: [banana_2]
  - id: a-043
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "no, it isn't"
    meant: [banana_2]
  - id: a-044
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "wrong"
    meant: [banana_2]
  - id: a-045
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "not that one"
    meant: [banana_2]
  - id: a-046
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "no, the other one"
    meant: [banana_2]
  - id: a-047
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "the other one"
    meant: [banana_2]
  - id: a-048
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "the other"
    meant: [banana_2]
  - id: a-049
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "absolutely not"
    meant: [banana_2]
  - id: a-050
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "definitely not"
    meant: [banana_2]
  - id: a-051
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "certainly not"
    meant: [banana_2]
  - id: a-052
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "of course not"
    meant: [banana_2]
  - id: a-053
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "I don't think so"
    meant: [banana_2]
  - id: a-054
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "i dont think so"
    meant: [banana_2]
  - id: a-055
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "probably not"
    meant: [banana_2]
  - id: a-056
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "not really"
    meant: [banana_2]
  - id: a-057
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "no way"
    meant: [banana_2]
  - id: a-058
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "not at all"
    meant: [banana_2]
  - id: a-059
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "that's wrong"
    meant: [banana_2]
  - id: a-060
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "incorrect"
    meant: [banana_2]
  - id: a-061
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "negative"
    meant: [banana_2]
  - id: a-062
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "not the left one"
    meant: [banana_2]
  - id: a-063
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "no, not the left one"
    meant: [banana_2]
  - id: a-064
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "not the one on the left"
    meant: [banana_2]
  - id: a-065
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "the one that is not on the left"
    meant: [banana_2]
  - id: a-066
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "the one that isn't on the left"
    meant: [banana_2]
  - id: a-067
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "anything but the left one"
    meant: [banana_2]
  - id: a-068
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "left? no"
    meant: [banana_2]
  - id: a-069
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "the right one"
    meant: [banana_2]
  - id: a-070
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "the one on the right"
    meant: [banana_2]
  - id: a-071
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "no, the right one"
    meant: [banana_2]
  - id: a-072
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "no the one on the right"
    meant: [banana_2]
  - id: a-073
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "it's the right one"
    meant: [banana_2]
  - id: a-074
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "I mean the right one"
    meant: [banana_2]
  - id: a-075
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "not left, right"
    meant: [banana_2]
  - id: a-076
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "the rightmost one"
    meant: [banana_2]
  - id: a-077
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "no, it's the other banana"
    meant: [banana_2]
  - id: a-078
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "nope, other one"
    meant: [banana_2]
  - id: a-079
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "no it's not"
    meant: [banana_2]
  - id: a-080
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "that's not it"
    meant: [banana_2]
  - id: a-081
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "not this one"
    meant: [banana_2]
  - id: a-082
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "wrong one"
    meant: [banana_2]
  - id: a-083
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "no no"
    meant: [banana_2]
  - id: a-084
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "No, I meant the other one."
    meant: [banana_2]
  - id: a-085
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "yes the right one"
    meant: ask_again
  - id: a-086
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "yes, the other one"
    meant: ask_again
  - id: a-087
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "no, the left one"
    meant: ask_again
  - id: a-088
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "no, the one on the left"
    meant: ask_again
  - id: a-089
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "yes no"
    meant: ask_again
  - id: a-090
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "the left one, no wait, the right one"
    meant: [banana_2]
  - id: a-091
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "the right one, sorry, I mean the left one"
    meant: [banana_1]
  - id: a-092
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "no wait, yes"
    meant: [banana_1]
  - id: a-093
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "yes, sorry, no"
    meant: [banana_2]
  - id: a-094
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "no... actually yes"
    meant: [banana_1]
  - id: a-095
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "yes, actually no, the other one"
    meant: [banana_2]
  - id: a-096
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "I don't know"
    meant: unsure
  - id: a-097
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "not sure"
    meant: unsure
  - id: a-098
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "I'm not sure"
    meant: unsure
  - id: a-099
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "no idea"
    meant: unsure
  - id: a-100
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "hard to say"
    meant: unsure
  - id: a-101
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "can't tell"
    meant: unsure
  - id: a-102
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "maybe"
    meant: unsure
  - id: a-103
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "hmm"
    meant: unsure
  - id: a-104
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "dunno"
    meant: unsure
  - id: a-105
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "what?"
    meant: repeat
  - id: a-106
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "sorry?"
    meant: repeat
  - id: a-107
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "pardon?"
    meant: repeat
  - id: a-108
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "can you repeat that?"
    meant: repeat
  - id: a-109
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "say that again please"
    meant: repeat
  - id: a-110
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "come again?"
    meant: repeat
  - id: a-111
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "could you repeat the question"
    meant: repeat
  - id: a-112
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "I didn't catch that"
    meant: repeat
  - id: a-113
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "one more time please"
    meant: repeat
  - id: a-114
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the right of the bowl?"
    about: [banana_2]
    answer: "yes"
    meant: [banana_2]
  - id: a-115
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the right of the bowl?"
    about: [banana_2]
    answer: "yes the right one"
    meant: [banana_2]
  - id: a-116
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the right of the bowl?"
    about: [banana_2]
    answer: "the right one"
    meant: [banana_2]
  - id: a-117
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the right of the bowl?"
    about: [banana_2]
    answer: "right"
    meant: [banana_2]
  - id: a-118
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the right of the bowl?"
    about: [banana_2]
    answer: "that's right"
    meant: [banana_2]
  - id: a-119
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the right of the bowl?"
    about: [banana_2]
    answer: "not the left one"
    meant: [banana_2]
  - id: a-120
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the right of the bowl?"
    about: [banana_2]
    answer: "no, not that one, the left one"
    meant: [banana_1]
  - id: a-121
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the right of the bowl?"
    about: [banana_2]
    answer: "no, the left one"
    meant: [banana_1]
  - id: a-122
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the right of the bowl?"
    about: [banana_2]
    answer: "the left one"
    meant: [banana_1]
  - id: a-123
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the right of the bowl?"
    about: [banana_2]
    answer: "the one on the left"
    meant: [banana_1]
  - id: a-124
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the right of the bowl?"
    about: [banana_2]
    answer: "leftmost"
    meant: [banana_1]
  - id: a-125
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the right of the bowl?"
    about: [banana_2]
    answer: "nope the left"
    meant: [banana_1]
  - id: a-126
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the right of the bowl?"
    about: [banana_2]
    answer: "no, the right one"
    meant: ask_again
  - id: a-127
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the right of the bowl?"
    about: [banana_2]
    answer: "yes, the left one"
    meant: ask_again
  - id: a-128
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the right of the bowl?"
    about: [banana_2]
    answer: "you got it"
    meant: [banana_2]
  - id: a-129
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the right of the bowl?"
    about: [banana_2]
    answer: "that's the one"
    meant: [banana_2]
  - id: a-130
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the right of the bowl?"
    about: [banana_2]
    answer: "no"
    meant: [banana_1]
  - id: a-131
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the right of the bowl?"
    about: [banana_2]
    answer: "I don't think so"
    meant: [banana_1]
  - id: a-132
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the right of the bowl?"
    about: [banana_2]
    answer: "not the right one"
    meant: [banana_1]
  - id: a-133
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the right of the bowl?"
    about: [banana_2]
    answer: "anything but the right one"
    meant: [banana_1]
  - id: a-134
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the right of the bowl?"
    about: [banana_2]
    answer: "the one that's not on the right"
    meant: [banana_1]
  - id: a-135
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the right of the bowl?"
    about: [banana_2]
    answer: "right? no"
    meant: [banana_1]
  - id: a-136
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the right of the bowl?"
    about: [banana_2]
    answer: "no, the other one"
    meant: [banana_1]
  - id: a-137
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the right of the bowl?"
    about: [banana_2]
    answer: "right, the one on the right"
    meant: [banana_2]
  - id: a-138
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the right of the bowl?"
    about: [banana_2]
    answer: "the left one, no sorry, the right one"
    meant: [banana_2]
  - id: a-139
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the right of the bowl?"
    about: [banana_2]
    answer: "hmm, I think so"
    meant: [banana_2]
  - id: a-140
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the right of the bowl?"
    about: [banana_2]
    answer: "yes I'm pretty sure"
    meant: [banana_2]
  - id: a-141
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana on your left side of the table?"
    about: [banana_1]
    answer: "yes"
    meant: [banana_1]
  - id: a-142
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana on your left side of the table?"
    about: [banana_1]
    answer: "yes, on my left"
    meant: [banana_1]
  - id: a-143
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana on your left side of the table?"
    about: [banana_1]
    answer: "no, on my right"
    meant: [banana_2]
  - id: a-144
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana on your left side of the table?"
    about: [banana_1]
    answer: "no"
    meant: [banana_2]
  - id: a-145
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana on your left side of the table?"
    about: [banana_1]
    answer: "it's on the right side"
    meant: [banana_2]
  - id: a-146
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana on your left side of the table?"
    about: [banana_1]
    answer: "the one on the right side"
    meant: [banana_2]
  - id: a-147
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana on your left side of the table?"
    about: [banana_1]
    answer: "correct, left side"
    meant: [banana_1]
  - id: a-148
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana on your left side of the table?"
    about: [banana_1]
    answer: "not on the left"
    meant: [banana_2]
  - id: a-149
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana on your left side of the table?"
    about: [banana_1]
    answer: "not the left side, the right side"
    meant: [banana_2]
  - id: a-150
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana on your left side of the table?"
    about: [banana_1]
    answer: "uh, no"
    meant: [banana_2]
  - id: a-151
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana on your left side of the table?"
    about: [banana_1]
    answer: "um yes"
    meant: [banana_1]
  - id: a-152
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana on your left side of the table?"
    about: [banana_1]
    answer: "yeah i think so"
    meant: [banana_1]
  - id: a-153
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana on your left side of the table?"
    about: [banana_1]
    answer: "nope, right side"
    meant: [banana_2]
  - id: a-154
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana on your left side of the table?"
    about: [banana_1]
    answer: "what did you say?"
    meant: repeat
  - id: a-155
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana close to the apple?"
    about: [banana_2]
    answer: "yes"
    meant: [banana_2]
  - id: a-156
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana close to the apple?"
    about: [banana_2]
    answer: "yes, the one by the apple"
    meant: [banana_2]
  - id: a-157
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana close to the apple?"
    about: [banana_2]
    answer: "no"
    meant: [banana_1]
  - id: a-158
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana close to the apple?"
    about: [banana_2]
    answer: "not that one"
    meant: [banana_1]
  - id: a-159
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana close to the apple?"
    about: [banana_2]
    answer: "no, the other one"
    meant: [banana_1]
  - id: a-160
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana close to the apple?"
    about: [banana_2]
    answer: "that's correct"
    meant: [banana_2]
  - id: a-161
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana close to the apple?"
    about: [banana_2]
    answer: "yes that's it"
    meant: [banana_2]
  - id: a-162
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana close to the apple?"
    about: [banana_2]
    answer: "nah the other one"
    meant: [banana_1]
  - id: a-163
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "I will use the banana next to the apple. Is that right?"
    about: [banana_2]
    answer: "yes"
    meant: [banana_2]
  - id: a-164
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "I will use the banana next to the apple. Is that right?"
    about: [banana_2]
    answer: "yes, that's right"
    meant: [banana_2]
  - id: a-165
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "I will use the banana next to the apple. Is that right?"
    about: [banana_2]
    answer: "correct"
    meant: [banana_2]
  - id: a-166
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "I will use the banana next to the apple. Is that right?"
    about: [banana_2]
    answer: "no"
    meant: [banana_1]
  - id: a-167
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "I will use the banana next to the apple. Is that right?"
    about: [banana_2]
    answer: "no, the other one"
    meant: [banana_1]
  - id: a-168
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "I will use the banana next to the apple. Is that right?"
    about: [banana_2]
    answer: "you got it"
    meant: [banana_2]
  - id: a-169
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "I will use the banana next to the apple. Is that right?"
    about: [banana_2]
    answer: "absolutely not"
    meant: [banana_1]
  - id: a-170
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "I will use the banana next to the apple. Is that right?"
    about: [banana_2]
    answer: "go ahead"
    meant: [banana_2]
  - id: a-171
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "I will use the banana next to the apple. Is that right?"
    about: [banana_2]
    answer: "yes go ahead"
    meant: [banana_2]
  - id: a-172
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "I will use the banana next to the apple. Is that right?"
    about: [banana_2]
    answer: "no, don't"
    meant: [banana_1]
  - id: a-173
    category: banana
    candidates: [banana_1, banana_2]
    names_said: true
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "banana two"
    meant: [banana_2]
  - id: a-174
    category: banana
    candidates: [banana_1, banana_2]
    names_said: true
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "banana one"
    meant: [banana_1]
  - id: a-175
    category: banana
    candidates: [banana_1, banana_2]
    names_said: true
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "no, banana two"
    meant: [banana_2]
  - id: a-176
    category: banana
    candidates: [banana_1, banana_2]
    names_said: true
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "banana 2"
    meant: [banana_2]
  - id: a-177
    category: banana
    candidates: [banana_1, banana_2]
    names_said: true
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "yes, banana one"
    meant: [banana_1]
  - id: a-178
    category: banana
    candidates: [banana_1, banana_2]
    names_said: true
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "yes banana two"
    meant: ask_again
  - id: a-179
    category: banana
    candidates: [banana_1, banana_2]
    names_said: true
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "number two"
    meant: [banana_2]
  - id: a-180
    category: banana
    candidates: [banana_1, banana_2]
    names_said: true
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "the second one"
    meant: ask_again
  - id: a-181
    category: banana
    candidates: [banana_1, banana_2]
    names_said: true
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "not banana one"
    meant: [banana_2]
  - id: a-182
    category: banana
    candidates: [banana_1, banana_2]
    names_said: true
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "banana one, no wait, banana two"
    meant: [banana_2]
  - id: a-183
    category: banana
    candidates: [banana_1, banana_2]
    names_said: true
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "yes"
    meant: [banana_1]
  - id: a-184
    category: banana
    candidates: [banana_1, banana_2]
    names_said: true
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "no"
    meant: [banana_2]
  - id: a-185
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "banana two"
    meant: ask_again
  - id: a-186
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the apple furthest to your left?"
    about: [apple_1]
    answer: "yes"
    meant: [apple_1]
  - id: a-187
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the apple furthest to your left?"
    about: [apple_1]
    answer: "no"
    meant: [apple_2, apple_3]
  - id: a-188
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the apple furthest to your left?"
    about: [apple_1]
    answer: "not the left one"
    meant: [apple_2, apple_3]
  - id: a-189
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the apple furthest to your left?"
    about: [apple_1]
    answer: "no, not the left one"
    meant: [apple_2, apple_3]
  - id: a-190
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the apple furthest to your left?"
    about: [apple_1]
    answer: "the middle one"
    meant: [apple_2]
  - id: a-191
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the apple furthest to your left?"
    about: [apple_1]
    answer: "the one in the middle"
    meant: [apple_2]
  - id: a-192
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the apple furthest to your left?"
    about: [apple_1]
    answer: "no, the middle one"
    meant: [apple_2]
  - id: a-193
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the apple furthest to your left?"
    about: [apple_1]
    answer: "the right one"
    meant: [apple_3]
  - id: a-194
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the apple furthest to your left?"
    about: [apple_1]
    answer: "the one on the right"
    meant: [apple_3]
  - id: a-195
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the apple furthest to your left?"
    about: [apple_1]
    answer: "no, the rightmost"
    meant: [apple_3]
  - id: a-196
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the apple furthest to your left?"
    about: [apple_1]
    answer: "the second from the left"
    meant: [apple_2]
  - id: a-197
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the apple furthest to your left?"
    about: [apple_1]
    answer: "the second one from the left"
    meant: [apple_2]
  - id: a-198
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the apple furthest to your left?"
    about: [apple_1]
    answer: "second from the right"
    meant: [apple_2]
  - id: a-199
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the apple furthest to your left?"
    about: [apple_1]
    answer: "the third from the left"
    meant: [apple_3]
  - id: a-200
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the apple furthest to your left?"
    about: [apple_1]
    answer: "the first one from the right"
    meant: [apple_3]
  - id: a-201
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the apple furthest to your left?"
    about: [apple_1]
    answer: "anything but the left one"
    meant: [apple_2, apple_3]
  - id: a-202
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the apple furthest to your left?"
    about: [apple_1]
    answer: "the other one"
    meant: [apple_2, apple_3]
  - id: a-203
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the apple furthest to your left?"
    about: [apple_1]
    answer: "not that one"
    meant: [apple_2, apple_3]
  - id: a-204
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the apple furthest to your left?"
    about: [apple_1]
    answer: "the left one"
    meant: [apple_1]
  - id: a-205
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the apple furthest to your left?"
    about: [apple_1]
    answer: "yes, the leftmost"
    meant: [apple_1]
  - id: a-206
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the apple furthest to your left?"
    about: [apple_1]
    answer: "yes, the middle one"
    meant: ask_again
  - id: a-207
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the apple furthest to your left?"
    about: [apple_1]
    answer: "no, the left one"
    meant: ask_again
  - id: a-208
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the apple furthest to your left?"
    about: [apple_1]
    answer: "I don't think so"
    meant: [apple_2, apple_3]
  - id: a-209
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the apple furthest to your left?"
    about: [apple_1]
    answer: "the one in the center"
    meant: [apple_2]
  - id: a-210
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the apple furthest to your left?"
    about: [apple_1]
    answer: "center one"
    meant: [apple_2]
  - id: a-211
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the apple furthest to your left?"
    about: [apple_1]
    answer: "the middle"
    meant: [apple_2]
  - id: a-212
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the apple furthest to your left?"
    about: [apple_1]
    answer: "not the middle one"
    meant: [apple_1, apple_3]
  - id: a-213
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the apple furthest to your left?"
    about: [apple_1]
    answer: "not the right one"
    meant: [apple_1, apple_2]
  - id: a-214
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the apple furthest to your left?"
    about: [apple_1]
    answer: "no, not the right one either"
    meant: [apple_2]
  - id: a-215
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the apple furthest to your left?"
    about: [apple_1]
    answer: "neither the left nor the right"
    meant: [apple_2]
  - id: a-216
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the apple furthest to your left?"
    about: [apple_1]
    answer: "it's the one on the far right"
    meant: [apple_3]
  - id: a-217
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the apple furthest to your left?"
    about: [apple_1]
    answer: "the middle one, no wait, the right one"
    meant: [apple_3]
  - id: a-218
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the apple furthest to your left?"
    about: [apple_1]
    answer: "yes you got it"
    meant: [apple_1]
  - id: a-219
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the second apple from your left?"
    about: [apple_2]
    answer: "yes"
    meant: [apple_2]
  - id: a-220
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the second apple from your left?"
    about: [apple_2]
    answer: "no"
    meant: [apple_1, apple_3]
  - id: a-221
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the second apple from your left?"
    about: [apple_2]
    answer: "not the middle one"
    meant: [apple_1, apple_3]
  - id: a-222
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the second apple from your left?"
    about: [apple_2]
    answer: "no, the left one"
    meant: [apple_1]
  - id: a-223
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the second apple from your left?"
    about: [apple_2]
    answer: "no, the one on the right"
    meant: [apple_3]
  - id: a-224
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the second apple from your left?"
    about: [apple_2]
    answer: "yes the middle one"
    meant: [apple_2]
  - id: a-225
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the second apple from your left?"
    about: [apple_2]
    answer: "the middle one"
    meant: [apple_2]
  - id: a-226
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the second apple from your left?"
    about: [apple_2]
    answer: "that's the one"
    meant: [apple_2]
  - id: a-227
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the second apple from your left?"
    about: [apple_2]
    answer: "no, the middle one"
    meant: ask_again
  - id: a-228
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the second apple from your left?"
    about: [apple_2]
    answer: "the second from the left"
    meant: [apple_2]
  - id: a-229
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the second apple from your left?"
    about: [apple_2]
    answer: "the second one from the right"
    meant: [apple_2]
  - id: a-230
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the second apple from your left?"
    about: [apple_2]
    answer: "not the left one"
    meant: [apple_2, apple_3]
  - id: a-231
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the second apple from your left?"
    about: [apple_2]
    answer: "I think so"
    meant: [apple_2]
  - id: a-232
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the second apple from your left?"
    about: [apple_2]
    answer: "i dont know"
    meant: unsure
  - id: a-233
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the second apple from your left?"
    about: [apple_2]
    answer: "can you say it again"
    meant: repeat
  - id: a-234
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the apple furthest to your right?"
    about: [apple_3]
    answer: "yes"
    meant: [apple_3]
  - id: a-235
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the apple furthest to your right?"
    about: [apple_3]
    answer: "no"
    meant: [apple_1, apple_2]
  - id: a-236
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the apple furthest to your right?"
    about: [apple_3]
    answer: "not the right one"
    meant: [apple_1, apple_2]
  - id: a-237
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the apple furthest to your right?"
    about: [apple_3]
    answer: "the left one"
    meant: [apple_1]
  - id: a-238
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the apple furthest to your right?"
    about: [apple_3]
    answer: "no, the middle one"
    meant: [apple_2]
  - id: a-239
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the apple furthest to your right?"
    about: [apple_3]
    answer: "rightmost, yes"
    meant: [apple_3]
  - id: a-240
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the apple furthest to your right?"
    about: [apple_3]
    answer: "nope, the one in the middle"
    meant: [apple_2]
  - id: a-241
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the apple furthest to your right?"
    about: [apple_3]
    answer: "no, the one furthest to the left"
    meant: [apple_1]
  - id: a-242
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the apple furthest to your right?"
    about: [apple_3]
    answer: "the third one from the left"
    meant: [apple_3]
  - id: a-243
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the apple furthest to your right?"
    about: [apple_3]
    answer: "yes, the left one"
    meant: ask_again
  - id: a-244
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the apple furthest to your right?"
    about: [apple_3]
    answer: "the first from the left"
    meant: [apple_1]
  - id: a-245
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it the apple furthest to your right?"
    about: [apple_3]
    answer: "definitely not"
    meant: [apple_1, apple_2]
  - id: a-246
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it one of the two apples on your left?"
    about: [apple_1, apple_2]
    answer: "yes"
    meant: [apple_1, apple_2]
  - id: a-247
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it one of the two apples on your left?"
    about: [apple_1, apple_2]
    answer: "no"
    meant: [apple_3]
  - id: a-248
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it one of the two apples on your left?"
    about: [apple_1, apple_2]
    answer: "no, the one on the right"
    meant: [apple_3]
  - id: a-249
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it one of the two apples on your left?"
    about: [apple_1, apple_2]
    answer: "the right one"
    meant: [apple_3]
  - id: a-250
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it one of the two apples on your left?"
    about: [apple_1, apple_2]
    answer: "the left one"
    meant: [apple_1]
  - id: a-251
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it one of the two apples on your left?"
    about: [apple_1, apple_2]
    answer: "yes, the middle one"
    meant: [apple_2]
  - id: a-252
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it one of the two apples on your left?"
    about: [apple_1, apple_2]
    answer: "yes, the right one"
    meant: ask_again
  - id: a-253
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it one of the two apples on your left?"
    about: [apple_1, apple_2]
    answer: "not the right one"
    meant: [apple_1, apple_2]
  - id: a-254
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it one of the two apples on your left?"
    about: [apple_1, apple_2]
    answer: "I think so"
    meant: [apple_1, apple_2]
  - id: a-255
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: false
    question: "Is it one of the two apples on your left?"
    about: [apple_1, apple_2]
    answer: "I don't think so"
    meant: [apple_3]
  - id: a-256
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: true
    question: "Is the apple behind the cup?"
    about: [apple_2]
    answer: "apple three"
    meant: [apple_3]
  - id: a-257
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: true
    question: "Is the apple behind the cup?"
    about: [apple_2]
    answer: "apple one"
    meant: [apple_1]
  - id: a-258
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: true
    question: "Is the apple behind the cup?"
    about: [apple_2]
    answer: "no, apple three"
    meant: [apple_3]
  - id: a-259
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: true
    question: "Is the apple behind the cup?"
    about: [apple_2]
    answer: "yes, apple two"
    meant: [apple_2]
  - id: a-260
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: true
    question: "Is the apple behind the cup?"
    about: [apple_2]
    answer: "no, apple two"
    meant: ask_again
  - id: a-261
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: true
    question: "Is the apple behind the cup?"
    about: [apple_2]
    answer: "number one"
    meant: [apple_1]
  - id: a-262
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: true
    question: "Is the apple behind the cup?"
    about: [apple_2]
    answer: "not apple one"
    meant: [apple_2, apple_3]
  - id: a-263
    category: apple
    candidates: [apple_1, apple_2, apple_3]
    names_said: true
    question: "Is the apple behind the cup?"
    about: [apple_2]
    answer: "apple 3"
    meant: [apple_3]
  - id: a-264
    category: bowl
    candidates: [bowl_1, bowl_2]
    names_said: false
    question: "Is the bowl to the left of the cup?"
    about: [bowl_1]
    answer: "yes"
    meant: [bowl_1]
  - id: a-265
    category: bowl
    candidates: [bowl_1, bowl_2]
    names_said: false
    question: "Is the bowl to the left of the cup?"
    about: [bowl_1]
    answer: "no"
    meant: [bowl_2]
  - id: a-266
    category: bowl
    candidates: [bowl_1, bowl_2]
    names_said: false
    question: "Is the bowl to the left of the cup?"
    about: [bowl_1]
    answer: "the other bowl"
    meant: [bowl_2]
  - id: a-267
    category: bowl
    candidates: [bowl_1, bowl_2]
    names_said: false
    question: "Is the bowl to the left of the cup?"
    about: [bowl_1]
    answer: "not the left one"
    meant: [bowl_2]
  - id: a-268
    category: bowl
    candidates: [bowl_1, bowl_2]
    names_said: false
    question: "Is the bowl to the left of the cup?"
    about: [bowl_1]
    answer: "the right one"
    meant: [bowl_2]
  - id: a-269
    category: bowl
    candidates: [bowl_1, bowl_2]
    names_said: false
    question: "Is the bowl to the left of the cup?"
    about: [bowl_1]
    answer: "the bowl on the right"
    meant: [bowl_2]
  - id: a-270
    category: bowl
    candidates: [bowl_1, bowl_2]
    names_said: false
    question: "Is the bowl to the left of the cup?"
    about: [bowl_1]
    answer: "no, the bowl on the right"
    meant: [bowl_2]
  - id: a-271
    category: bowl
    candidates: [bowl_1, bowl_2]
    names_said: false
    question: "Is the bowl to the left of the cup?"
    about: [bowl_1]
    answer: "yes, the left bowl"
    meant: [bowl_1]
  - id: a-272
    category: bowl
    candidates: [bowl_1, bowl_2]
    names_said: false
    question: "Is the bowl to the left of the cup?"
    about: [bowl_1]
    answer: "the left bowl"
    meant: [bowl_1]
  - id: a-273
    category: bowl
    candidates: [bowl_1, bowl_2]
    names_said: false
    question: "Is the bowl to the left of the cup?"
    about: [bowl_1]
    answer: "you got it"
    meant: [bowl_1]
  - id: a-274
    category: bowl
    candidates: [bowl_1, bowl_2]
    names_said: false
    question: "Is the bowl to the left of the cup?"
    about: [bowl_1]
    answer: "nope"
    meant: [bowl_2]
  - id: a-275
    category: bowl
    candidates: [bowl_1, bowl_2]
    names_said: false
    question: "Is the bowl to the left of the cup?"
    about: [bowl_1]
    answer: "no, the left bowl"
    meant: ask_again
  - id: a-276
    category: bowl
    candidates: [bowl_1, bowl_2]
    names_said: false
    question: "Is the bowl to the left of the cup?"
    about: [bowl_1]
    answer: "yes, the right bowl"
    meant: ask_again
  - id: a-277
    category: bowl
    candidates: [bowl_1, bowl_2]
    names_said: false
    question: "Is the bowl to the left of the cup?"
    about: [bowl_1]
    answer: "I'm not sure"
    meant: unsure
  - id: a-278
    category: bowl
    candidates: [bowl_1, bowl_2]
    names_said: false
    question: "Is the bowl behind the cup?"
    about: [bowl_2]
    answer: "yes"
    meant: [bowl_2]
  - id: a-279
    category: bowl
    candidates: [bowl_1, bowl_2]
    names_said: false
    question: "Is the bowl behind the cup?"
    about: [bowl_2]
    answer: "no"
    meant: [bowl_1]
  - id: a-280
    category: bowl
    candidates: [bowl_1, bowl_2]
    names_said: false
    question: "Is the bowl behind the cup?"
    about: [bowl_2]
    answer: "the other one"
    meant: [bowl_1]
  - id: a-281
    category: bowl
    candidates: [bowl_1, bowl_2]
    names_said: false
    question: "Is the bowl behind the cup?"
    about: [bowl_2]
    answer: "nope, not that one"
    meant: [bowl_1]
  - id: a-282
    category: bowl
    candidates: [bowl_1, bowl_2]
    names_said: false
    question: "Is the bowl behind the cup?"
    about: [bowl_2]
    answer: "yep that one"
    meant: [bowl_2]
  - id: a-283
    category: bowl
    candidates: [bowl_1, bowl_2]
    names_said: false
    question: "Is the bowl behind the cup?"
    about: [bowl_2]
    answer: "i think so"
    meant: [bowl_2]
  - id: a-284
    category: bowl
    candidates: [bowl_1, bowl_2]
    names_said: false
    question: "Is the bowl behind the cup?"
    about: [bowl_2]
    answer: "I do not think so"
    meant: [bowl_1]
  - id: a-285
    category: bowl
    candidates: [bowl_1, bowl_2]
    names_said: false
    question: "Is the bowl behind the cup?"
    about: [bowl_2]
    answer: "that is correct"
    meant: [bowl_2]
  - id: a-286
    category: bowl
    candidates: [bowl_1, bowl_2]
    names_said: false
    question: "Is the bowl behind the cup?"
    about: [bowl_2]
    answer: "that is not correct"
    meant: [bowl_1]
  - id: a-287
    category: bowl
    candidates: [bowl_1, bowl_2]
    names_said: false
    question: "Is the bowl behind the cup?"
    about: [bowl_2]
    answer: "that's not right"
    meant: [bowl_1]
  - id: a-288
    category: bowl
    candidates: [bowl_1, bowl_2]
    names_said: false
    question: "Is the bowl behind the cup?"
    about: [bowl_2]
    answer: "sure is"
    meant: [bowl_2]
  - id: a-289
    category: bowl
    candidates: [bowl_1, bowl_2]
    names_said: false
    question: "Is the bowl behind the cup?"
    about: [bowl_2]
    answer: "no it is not"
    meant: [bowl_1]
  - id: a-290
    category: cup
    candidates: [cup_1, cup_2, cup_3, cup_4]
    names_said: false
    question: "Is it the second cup from your left?"
    about: [cup_2]
    answer: "yes"
    meant: [cup_2]
  - id: a-291
    category: cup
    candidates: [cup_1, cup_2, cup_3, cup_4]
    names_said: false
    question: "Is it the second cup from your left?"
    about: [cup_2]
    answer: "no"
    meant: [cup_1, cup_3, cup_4]
  - id: a-292
    category: cup
    candidates: [cup_1, cup_2, cup_3, cup_4]
    names_said: false
    question: "Is it the second cup from your left?"
    about: [cup_2]
    answer: "the leftmost one"
    meant: [cup_1]
  - id: a-293
    category: cup
    candidates: [cup_1, cup_2, cup_3, cup_4]
    names_said: false
    question: "Is it the second cup from your left?"
    about: [cup_2]
    answer: "the rightmost one"
    meant: [cup_4]
  - id: a-294
    category: cup
    candidates: [cup_1, cup_2, cup_3, cup_4]
    names_said: false
    question: "Is it the second cup from your left?"
    about: [cup_2]
    answer: "the second from the left"
    meant: [cup_2]
  - id: a-295
    category: cup
    candidates: [cup_1, cup_2, cup_3, cup_4]
    names_said: false
    question: "Is it the second cup from your left?"
    about: [cup_2]
    answer: "the second from the right"
    meant: [cup_3]
  - id: a-296
    category: cup
    candidates: [cup_1, cup_2, cup_3, cup_4]
    names_said: false
    question: "Is it the second cup from your left?"
    about: [cup_2]
    answer: "the third from the left"
    meant: [cup_3]
  - id: a-297
    category: cup
    candidates: [cup_1, cup_2, cup_3, cup_4]
    names_said: false
    question: "Is it the second cup from your left?"
    about: [cup_2]
    answer: "the middle one"
    meant: ask_again
  - id: a-298
    category: cup
    candidates: [cup_1, cup_2, cup_3, cup_4]
    names_said: false
    question: "Is it the second cup from your left?"
    about: [cup_2]
    answer: "not the left one"
    meant: [cup_2, cup_3, cup_4]
  - id: a-299
    category: cup
    candidates: [cup_1, cup_2, cup_3, cup_4]
    names_said: false
    question: "Is it the second cup from your left?"
    about: [cup_2]
    answer: "the one on the far left"
    meant: [cup_1]
  - id: a-300
    category: cup
    candidates: [cup_1, cup_2, cup_3, cup_4]
    names_said: false
    question: "Is it the second cup from your left?"
    about: [cup_2]
    answer: "no, the second from the right"
    meant: [cup_3]
  - id: a-301
    category: cup
    candidates: [cup_1, cup_2, cup_3, cup_4]
    names_said: false
    question: "Is it the second cup from your left?"
    about: [cup_2]
    answer: "yes, the second from the left"
    meant: [cup_2]
  - id: a-302
    category: cup
    candidates: [cup_1, cup_2, cup_3, cup_4]
    names_said: false
    question: "Is it the second cup from your left?"
    about: [cup_2]
    answer: "the last one on the right"
    meant: [cup_4]
  - id: a-303
    category: cup
    candidates: [cup_1, cup_2, cup_3, cup_4]
    names_said: false
    question: "Is it the second cup from your left?"
    about: [cup_2]
    answer: "the first one on the left"
    meant: [cup_1]
  - id: a-304
    category: cup
    candidates: [cup_1, cup_2, cup_3, cup_4]
    names_said: false
    question: "Is it the second cup from your left?"
    about: [cup_2]
    answer: "second one from the left, yes"
    meant: [cup_2]
  - id: a-305
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "Yes, that's the banana I want"
    meant: [banana_1]
  - id: a-306
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "No, I want the other one"
    meant: [banana_2]
  - id: a-307
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "Not that banana"
    meant: [banana_2]
  - id: a-308
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "That's the wrong one"
    meant: [banana_2]
  - id: a-309
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "No - the one on the right"
    meant: [banana_2]
  - id: a-310
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "Correct!"
    meant: [banana_1]
  - id: a-311
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "yeah, go for it"
    meant: [banana_1]
  - id: a-312
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "nope, wrong banana"
    meant: [banana_2]
  - id: a-313
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "yes, the banana on the left"
    meant: [banana_1]
  - id: a-314
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "the banana on the right"
    meant: [banana_2]
  - id: a-315
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "take the right one"
    meant: [banana_2]
  - id: a-316
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "pick the other one"
    meant: [banana_2]
  - id: a-317
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "I want the one on the right"
    meant: [banana_2]
  - id: a-318
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "I'd say yes"
    meant: [banana_1]
  - id: a-319
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "Nope, that's not it."
    meant: [banana_2]
  - id: a-320
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "Yep, that's it!"
    meant: [banana_1]
  - id: a-321
    category: banana
    candidates: [banana_1, banana_2]
    names_said: false
    question: "Is the banana to the left of the bowl?"
    about: [banana_1]
    answer: "uh no"
    meant: [banana_2]
