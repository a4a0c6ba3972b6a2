# tests/cli: being written
