"""Analysis of derived models: road inputs, time and frequency responses, metrics, plots."""
