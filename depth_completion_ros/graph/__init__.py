"""What drives the node graph from outside: the launcher (`dcr launch`), the client that hears and
drives a running graph (GraphListener, GraphSession), `dcr demo` and `dcr bench-graph`."""
