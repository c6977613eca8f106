<root><camera></camera></root>
