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
        object: banana
        frame: bowl
        position: [0.023, 0.003, 0.056]
        tolerance_m: 0.1
        shape: cylinder
      - type: sequence
        children:
        - type: fallback
          children:
          - type: in_gripper
            object: banana
          - type: sequence
            children:
            - type: fallback
              children:
              - type: gripper_open
              - type: open_gripper
            - type: pick
              object: banana
              position: [0.002667, -0.007667, -0.01]
              orientation: [0.982645, 0.185498, 0.0, 0.0]
        - type: drop
          object: banana
          frame: bowl
          position: [0.023, 0.003, 0.056]
          orientation: [0.848327, -0.529472, 0.0, 0.0]
    - type: in_gripper
      object: none
    - type: gripper_open
root:
  type: sequence
  children: [{type: scene_clear}]
