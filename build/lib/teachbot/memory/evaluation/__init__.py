"""The paper's evaluation: manifest datasets, the leave-one-group-out protocol, its report."""
