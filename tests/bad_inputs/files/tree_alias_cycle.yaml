format: clarify-bt-tree/1
root: &r {type: sequence, children: [*r]}
