# expect: YAML
{{{ not: yaml: [
