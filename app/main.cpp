// Placeholder entry until the CLI lands.
int main() { return 0; }
