# The bad-input corpus: each case is a command line, the exit status it must give and the one line it
# must print on stderr (a regular expression searched in that line). tests/test_bad_inputs.py runs every
# case (in-process; the cases marked `subprocess: true` as a real process, with a timeout, because a hang
# there is the bug they guard against).
#
# Placeholders: {files} this folder's files/, {tmp} a fresh temporary folder, {fifo} a FIFO in it,
# {dir} an existing folder, {nonempty} a folder with a file in it, {big} a 2 MiB file of YAML comments,
# {mixed} a demonstration folder whose info.yaml says 3 but which holds 5 demonstrations.
# {tree} and {scene} are the valid tree and scene of files/.

# -- scenes -----------------------------------------------------------------------------------------
- {name: scene number of 400 digits, argv: [run, --tree, "{tree}", --scene, "{files}/scene_huge_number.yaml"],
   message: 'scene_huge_number.yaml: objects\[0\]\.position\[0\]: expected a number in range, got an integer of 401 digits'}
- {name: /dev/zero as a scene, argv: [run, --tree, "{tree}", --scene, /dev/zero], message: '/dev/zero: is a device, not a scene file'}
- {name: a FIFO as a scene, subprocess: true, argv: [run, --tree, "{tree}", --scene, "{fifo}"], message: 'is a FIFO \(named pipe\), not a scene file'}
- {name: a folder as a scene, argv: [run, --tree, "{tree}", --scene, "{dir}"], message: ': is a folder, not a scene file'}
- {name: a missing scene, argv: [run, --tree, "{tree}", --scene, "{tmp}/nope.yaml"], message: 'nope.yaml: no such file \(expected a scene file\)'}
- {name: a scene over the size cap, argv: [run, --tree, "{tree}", --scene, "{big}"], message: 'bytes, more than a scene file may have \(1048576 bytes\)'}
- {name: category given twice, argv: [run, --tree, "{tree}", --scene, "{files}/scene_duplicate_category.yaml"],
   message: "scene_duplicate_category.yaml: line 2: key 'category' given twice \\(lines 2 and 2\\)"}
- {name: objects given twice, argv: [run, --tree, "{tree}", --scene, "{files}/scene_duplicate_objects.yaml"],
   message: "scene_duplicate_objects.yaml: line 3: key 'objects' given twice \\(lines 1 and 3\\)"}
- {name: an unknown top-level key, argv: [run, --tree, "{tree}", --scene, "{files}/scene_unknown_top_key.yaml"],
   message: "scene_unknown_top_key.yaml: unknown key 'lighting' \\(known: objects, user, events\\)"}
- {name: user misspelt, argv: [run, --tree, "{tree}", --scene, "{files}/scene_misspelt_user.yaml"],
   message: "scene_misspelt_user.yaml: unknown key 'usr'; did you mean 'user'\\?"}
- {name: events misspelt, argv: [run, --tree, "{tree}", --scene, "{files}/scene_misspelt_events.yaml"],
   message: "scene_misspelt_events.yaml: unknown key 'event'; did you mean 'events'\\?"}
- {name: a key of an event misspelt, argv: [run, --tree, "{tree}", --scene, "{files}/scene_misspelt_event_key.yaml"],
   message: "events\\[0\\]: unknown key 'at_questoin'; did you mean 'at_question'\\?"}
- {name: an event removing no object, argv: [run, --tree, "{tree}", --scene, "{files}/scene_event_index.yaml"],
   message: 'events\[0\]\.remove: expected the index of an object \(0\.\.2\), got 7'}
- {name: an unknown key of an object, argv: [run, --tree, "{tree}", --scene, "{files}/scene_unknown_object_key.yaml"],
   message: "objects\\[0\\]: unknown key 'colour' \\(known: category, position, yaw, intended\\)"}
- {name: a YAML alias bomb as a scene, argv: [run, --tree, "{tree}", --scene, "{files}/scene_alias_bomb.yaml"],
   message: 'scene_alias_bomb.yaml: line 2: aliases \(\*a\) are not accepted; write the value out'}
- {name: a NaN yaw, argv: [run, --tree, "{tree}", --scene, "{files}/scene_nan_yaw.yaml"], message: 'objects\[0\]\.yaw: expected a finite number, got nan'}
- {name: a coordinate that is a word, argv: [run, --tree, "{tree}", --scene, "{files}/scene_position_string.yaml"],
   message: "objects\\[0\\]\\.position\\[1\\]: expected a number, got 'zero'"}
- {name: three coordinates, argv: [run, --tree, "{tree}", --scene, "{files}/scene_three_coordinates.yaml"],
   message: 'objects\[0\]\.position: tuple should have at most 2 items, not 3'}
- {name: intended given as 1, argv: [run, --tree, "{tree}", --scene, "{files}/scene_bool_intended.yaml"],
   message: 'objects\[0\]\.intended: expected true or false, got 1'}
- {name: an unknown category, argv: [run, --tree, "{tree}", --scene, "{files}/scene_unknown_category.yaml"],
   message: "objects\\[0\\]\\.category: unknown category 'bananna'; did you mean 'banana'\\?"}
- {name: an object off the table, argv: [run, --tree, "{tree}", --scene, "{files}/scene_off_table.yaml"], message: 'obj0 \(banana\) at \(1\.500, 0\.000\) is off the table'}
- {name: an empty scene, argv: [run, --tree, "{tree}", --scene, "{files}/scene_empty.yaml"], message: 'scene_empty.yaml: the document is empty; expected a mapping'}
- {name: a list as a scene, argv: [run, --tree, "{tree}", --scene, "{files}/scene_list.yaml"], message: "scene_list.yaml: top level: expected a mapping, got \\['banana', 'bowl'\\]"}
- {name: nesting 900 deep in a scene, argv: [run, --tree, "{tree}", --scene, "{files}/scene_deep.yaml"], message: 'scene_deep.yaml: line 1: nested more than 64 levels deep'}
- {name: a date as a yaw, argv: [run, --tree, "{tree}", --scene, "{files}/scene_timestamp.yaml"], message: 'objects\[0\]\.yaw: expected a number, got datetime\.date\(2001, 12, 14\)'}
- {name: a binary scene, argv: [run, --tree, "{tree}", --scene, "{files}/scene_binary.yaml"], message: 'scene_binary.yaml: not UTF-8 text \(byte 13\); a scene file is text'}
- {name: malformed YAML, argv: [run, --tree, "{tree}", --scene, "{files}/scene_malformed.yaml"], message: 'scene_malformed.yaml: line 2: malformed YAML'}
- {name: record-demos with a bad scene, argv: [record-demos, --scene, "{files}/scene_misspelt_user.yaml", -o, "{tmp}/d"], message: "did you mean 'user'\\?"}

# -- trees ------------------------------------------------------------------------------------------
- {name: a tree alias cycle (run), argv: [run, --tree, "{files}/tree_alias_cycle.yaml", --scene, "{scene}"], message: 'tree_alias_cycle.yaml: line 2: aliases \(\*r\) are not accepted'}
- {name: a tree alias cycle (export), argv: [export, "{files}/tree_alias_cycle.yaml", --format, paper], message: 'tree_alias_cycle.yaml: line 2: aliases \(\*r\) are not accepted'}
- {name: a tree alias bomb (run), argv: [run, --tree, "{files}/tree_alias_bomb.yaml", --scene, "{scene}"], message: 'tree_alias_bomb.yaml: line 3: aliases \(\*a\) are not accepted'}
- {name: a tree alias bomb (export), argv: [export, "{files}/tree_alias_bomb.yaml", --format, btcpp], message: 'tree_alias_bomb.yaml: line 3: aliases \(\*a\) are not accepted'}
- {name: a tree nested 900 deep (run), argv: [run, --tree, "{files}/tree_deep.yaml", --scene, "{scene}"], message: 'tree_deep.yaml: line 2: nested more than 64 levels deep'}
- {name: a tree nested 900 deep (export), argv: [export, "{files}/tree_deep.yaml", --format, yaml], message: 'tree_deep.yaml: line 2: nested more than 64 levels deep'}
- {name: a pick position that is text, argv: [run, --tree, "{files}/tree_pick_position_string.yaml", --scene, "{scene}"],
   message: "root\\.children\\[1\\]\\.children\\[0\\]\\.children\\[1\\]\\.children\\[0\\]\\.children\\[1\\]\\.children\\[1\\]\\.position: expected a list, got 'left of the bowl'"}
- {name: a pick position of two numbers, argv: [run, --tree, "{files}/tree_pick_position_two.yaml", --scene, "{scene}"], message: '\.children\[1\]\.position: too few items \(item \[2\] is missing\)'}
- {name: a NaN pick position, argv: [run, --tree, "{files}/tree_pick_position_nan.yaml", --scene, "{scene}"], message: '\.children\[1\]\.position\[0\]: expected a finite number, got nan'}
- {name: an all-zero orientation, argv: [run, --tree, "{files}/tree_orientation_zero.yaml", --scene, "{scene}"], message: '\.orientation: expected a unit quaternion \[x, y, z, w\], got one of length 0'}
- {name: an orientation of three numbers, argv: [run, --tree, "{files}/tree_orientation_three.yaml", --scene, "{scene}"], message: '\.orientation: too few items \(item \[3\] is missing\)'}
- {name: an unknown node parameter, argv: [export, "{files}/tree_unknown_parameter.yaml", --format, paper], message: "unknown key 'speed' \\(known: type, object, position, orientation\\)"}
- {name: a tolerance that is text, argv: [run, --tree, "{files}/tree_tolerance_string.yaml", --scene, "{scene}"], message: "\\.tolerance_m: expected a number, got 'ten centimetres'"}
- {name: a negative tolerance, argv: [run, --tree, "{files}/tree_tolerance_negative.yaml", --scene, "{scene}"], message: '\.tolerance_m: expected greater than 0, got -0\.1'}
- {name: an unknown node type, argv: [export, "{files}/tree_unknown_node.yaml", --format, paper], message: "root\\.children\\[0\\]\\.children\\[0\\]: unknown type 'scene_clean'; did you mean 'scene_clear'\\?"}
- {name: an unknown region shape, argv: [export, "{files}/tree_unknown_shape.yaml", --format, paper], message: "\\.shape: expected 'sphere' or 'cylinder', got 'cone'"}
- {name: two roots, argv: [export, "{files}/tree_two_roots.yaml", --format, paper], message: "tree_two_roots.yaml: line 43: key 'root' given twice \\(lines 2 and 43\\)"}
- {name: a wrong tree format, argv: [export, "{files}/tree_wrong_format.yaml", --format, paper], message: "format: expected 'clarify-bt-tree/1', got 'clarify-bt-tree/9'"}
- {name: no tree format, argv: [export, "{files}/tree_no_format.yaml", --format, paper], message: "tree_no_format.yaml: top level: missing key 'format'"}
- {name: children on a leaf, argv: [export, "{files}/tree_children_on_leaf.yaml", --format, paper], message: "root\\.children\\[0\\]\\.children\\[1\\]: unknown key 'children' \\(known: type\\)"}
- {name: a scene as a tree, argv: [export, "{scene}", --format, paper], message: "unknown key 'objects'"}
- {name: a FIFO as a tree, subprocess: true, argv: [export, "{fifo}", --format, paper], message: 'is a FIFO \(named pipe\), not a tree file'}
- {name: /dev/zero as a tree, argv: [export, /dev/zero, --format, paper], message: '/dev/zero: is a device, not a tree file'}

# -- WAV files (transcribe, and WAV lines of an answers file) ---------------------------------------
- {name: a WAV with zero channels, argv: [transcribe, "{files}/wav_zero_channels.wav"], message: 'wav_zero_channels.wav: WAV header says 0 channels, expected 1 to 8'}
- {name: a WAV at 1 Hz, argv: [transcribe, "{files}/wav_rate_1hz.wav"], message: 'wav_rate_1hz.wav: WAV header says a sample rate of 1 Hz, expected 8000 to 192000 Hz'}
- {name: a 40 KB WAV at 7 Hz, argv: [transcribe, "{files}/wav_rate_7hz_40k.wav"], message: 'a sample rate of 7 Hz, expected 8000 to 192000 Hz'}
- {name: a WAV whose data chunk is longer than the file, argv: [transcribe, "{files}/wav_data_longer_than_file.wav"], message: 'truncated WAV \(data chunk says 10000000 bytes, the file holds 3200\)'}
- {name: a WAV of 12 bits, argv: [transcribe, "{files}/wav_12_bits.wav"], message: 'WAV header says 12 bits per sample'}
- {name: an mp3 as a WAV, argv: [transcribe, "{files}/wav_not_riff.wav"], message: 'not a WAV file \(no RIFF/WAVE header\)'}
- {name: an empty WAV, argv: [transcribe, "{files}/wav_empty.wav"], message: 'empty file \(0 bytes\)'}
- {name: a FIFO as a WAV, subprocess: true, argv: [transcribe, "{fifo}"], message: 'is a FIFO \(named pipe\), not a WAV file'}
- {name: a folder as a WAV, argv: [transcribe, "{dir}"], message: 'is a folder, not a WAV file'}

# -- answers files ----------------------------------------------------------------------------------
- {name: demo --answers missing, argv: [demo, --answers, "{tmp}/nope.txt"], message: 'nope.txt: no such file \(expected an answers file\)'}
- {name: demo --answers a folder, argv: [demo, --answers, "{dir}"], message: 'is a folder, not an answers file'}
- {name: run --answers a FIFO, subprocess: true, argv: [run, --tree, "{tree}", --scene, "{scene}", --answers, "{fifo}"], message: 'is a FIFO \(named pipe\), not an answers file'}
- {name: an answers line naming a FIFO, subprocess: true, argv: [run, --tree, "{tree}", --scene, "{scene}", --answers, "{tmp}/answers_fifo.txt"],
   message: 'answers_fifo.txt: line 1: .*fifo.wav: is a FIFO \(named pipe\), not a WAV file'}
- {name: an answers line naming a bad WAV, argv: [run, --tree, "{tree}", --scene, "{scene}", --answers, "{files}/answers_bad_wav.txt"],
   message: 'answers_bad_wav.txt: line 2: .*wav_zero_channels.wav: WAV header says 0 channels'}
- {name: a binary answers file, argv: [run, --tree, "{tree}", --scene, "{scene}", --answers, "{files}/answers_binary.txt"], message: 'not UTF-8 text \(byte 4\)'}
- {name: an answer of 400 characters, argv: [run, --tree, "{tree}", --scene, "{scene}", --answers, "{files}/answers_long_line.txt"],
   message: 'answers_long_line.txt: line 1: an answer of 399 characters, expected at most 200'}

# -- numeric options --------------------------------------------------------------------------------
- {name: learn --eps nan, argv: [learn, "{tmp}", --eps, nan], message: 'argument --eps: expected a finite number, got .nan.'}
- {name: learn --eps 0, argv: [learn, "{tmp}", --eps, "0"], message: 'argument --eps: expected metres in \(0, 1\], got .0.'}
- {name: demo --demonstrations 0, argv: [demo, --demonstrations, "0"], message: 'argument --demonstrations: expected a count in \[1, 50\], got .0.'}
- {name: --seed -1, argv: [run, --tree, "{tree}", --scene, "{scene}", --seed, "-1"], message: 'argument --seed: expected a seed in \[0, 2\*\*32\), got .-1.'}
- {name: --tick-hz nan, argv: [run, --tree, "{tree}", --scene, "{scene}", --tick-hz, nan], message: 'argument --tick-hz: expected a finite number'}
- {name: --tick-hz inf, argv: [run, --tree, "{tree}", --scene, "{scene}", --tick-hz, inf], message: 'argument --tick-hz: expected a finite number'}
- {name: --tick-hz 1e9, argv: [run, --tree, "{tree}", --scene, "{scene}", --tick-hz, "1e9"], message: 'argument --tick-hz: expected ticks per second in \[0\.01, 50\]'}
- {name: --tick-hz 1e-9, argv: [run, --tree, "{tree}", --scene, "{scene}", --tick-hz, "1e-9"], message: 'argument --tick-hz: expected ticks per second in \[0\.01, 50\]'}
- {name: --listen-timeout inf, argv: [demo, --listen-timeout, inf], message: 'argument --listen-timeout: expected a finite number'}
- {name: --listen-timeout 0, argv: [demo, --listen-timeout, "0"], message: 'argument --listen-timeout: expected seconds in \(0, 3600\]'}
- {name: --user-noise 0.7, argv: [demo, --user-noise, "0.7"], message: 'argument --user-noise: expected a probability in \[0, 0\.5\)'}
- {name: --slip-probability nan, argv: [demo, --slip-probability, nan], message: 'argument --slip-probability: expected a finite number'}
- {name: record-demos -n 0, argv: [record-demos, -n, "0", -o, "{tmp}/d"], message: 'argument -n: expected a count in \[1, 100\]'}
- {name: bench --rounds 0, argv: [bench, --rounds, "0"], message: 'argument --rounds: expected a count in \[1, 1000\]'}
- {name: say --rate 5, argv: [say, hello, --rate, "5"], message: 'argument --rate: expected words per minute in \[40, 600\]'}
- {name: a seed that is not a number, argv: [demo, --seed, one], message: "argument --seed: expected an integer, got 'one'"}

# -- output paths (checked before any work) ---------------------------------------------------------
- {name: say -o a folder, argv: [say, hello, -o, "{dir}"], message: 'is a folder; give the WAV a file name'}
- {name: run --report a folder, argv: [run, --tree, "{tree}", --scene, "{scene}", --report, "{dir}"], message: 'is a folder; give the report a file name'}
- {name: demo --report a folder, argv: [demo, --report, "{dir}"], message: 'is a folder; give the report a file name'}
- {name: run --render under a file, argv: [run, --tree, "{tree}", --scene, "{scene}", --render, "{tree}/x.svg"], message: 'tree.yaml is not a folder, so the rendering cannot be written there'}
- {name: learn -o a folder, argv: [learn, "{mixed}", -o, "{dir}"], message: 'is a folder; give the tree a file name'}
- {name: export -o a folder, argv: [export, "{tree}", --format, paper, -o, "{dir}"], message: 'is a folder; give the exported tree a file name'}
- {name: export -o /dev/null, argv: [export, "{tree}", --format, paper, -o, /dev/null], message: '/dev/null: is a device; give the exported tree a file name'}
- {name: bench --json a folder, argv: [bench, --json, "{dir}"], message: 'is a folder; give the benchmark JSON a file name'}

# -- demonstration folders --------------------------------------------------------------------------
- {name: a demonstration folder mixed from two recordings, argv: [learn, "{mixed}", -o, "{tmp}/t.yaml"], message: 'info.yaml says 3 demonstrations, the folder holds 5; it mixes two recordings'}
- {name: record-demos into a folder that holds something, argv: [record-demos, -o, "{nonempty}"], message: 'is not empty; choose a new folder, or --force to replace it whole'}
- {name: record-demos into a file, argv: [record-demos, -o, "{tree}"], message: 'is not a folder; give the demonstrations a folder name'}
- {name: learn a file, argv: [learn, "{tree}"], message: 'not a folder of demonstrations'}
- {name: an empty output path, argv: [export, "{tree}", --format, paper, -o, ""], message: 'no exported tree file given \(an empty path\)'}
- {name: record-demos into the object itself, argv: [record-demos, --target, banana, -o, "{tmp}/d"], message: "--object and --target are both 'banana'"}
- {name: a control character in a scene (found by fuzzing), argv: [run, --tree, "{tree}", --scene, "{files}/scene_control_char.yaml"],
   message: 'scene_control_char.yaml: character 30: #x001f is a control character YAML does not allow'}
