name: t
steps:
  a: {tool: /bin/sh}
