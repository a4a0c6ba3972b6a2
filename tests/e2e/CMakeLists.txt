# tests/e2e: being written
