# Learned from `record-demos --scene S --object carrot --target bowl --action place --seed 5` with S a carrot, a
# bowl and an apple: the place pose is the bowl's bottom, where a 15 cm carrot never rests, so the goal never holds.
format: clarify-bt-tree/1
root:
  type: sequence
  children:
  - type: fallback
    children:
    - type: scene_clear
    - type: disambiguate
  - type: sequence
    children:
    - type: fallback
      children:
      - type: object_roughly_at
        object: carrot
        frame: bowl
        position: [0.017763, -1.3e-05, 0.0]
        tolerance_m: 0.03
        shape: sphere
      - type: sequence
        children:
        - type: fallback
          children:
          - type: in_gripper
            object: carrot
          - type: sequence
            children:
            - type: fallback
              children:
              - type: gripper_open
              - type: open_gripper
            - type: pick
              object: carrot
              position: [-0.000163, -0.002322, -0.010872]
              orientation: [0.999681, -0.025269, 0.0, 0.0]
        - type: place
          object: carrot
          frame: bowl
          position: [0.017763, -1.3e-05, 0.0]
          orientation: [0.999912, 0.01326, 0.0, 0.0]
    - type: in_gripper
      object: none
    - type: gripper_open
