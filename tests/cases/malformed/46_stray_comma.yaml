# expect: case file is not valid YAML: unexpected character
# A comma outside a flow collection: yaml-cpp 0.7 loops forever on it (issue 1040); refused.
, LCID and
case: {name: stray comma}
