# A unix socket left in the folder (a debugger's, a language server's): it cannot be read at all.
verdict: invalid_submission
message: "'lsp\\.sock' is a socket, not a regular file"
build:
  - socket: lsp.sock
