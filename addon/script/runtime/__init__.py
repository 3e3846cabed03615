"""What a running script stands on: its memory model, libc, and the contract with the libraries
(``interface``)."""
