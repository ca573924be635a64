// PLACEHOLDER: keeps the library non-empty until its issue lands.
