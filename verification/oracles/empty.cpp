// Keeps the oracle library non-empty before any oracle exists.
