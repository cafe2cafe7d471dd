# monitor/: the composition root and the `scorpius` executable. May use: everything.
