# "length" indented with a tab (an editor set to indent with tabs). YAML
# indents with spaces only; yaml-cpp alone says "illegal map value" at the colon.
ocmb: 1
units:
	length: in
  angle: deg
hexapod:
  struts: []
pose: {position: [0, 0, 1], rpy: [0, 0, 0]}
