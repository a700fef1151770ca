# expect 2: 36_tab.yaml:5:1: YAML syntax error | (line 5 is indented with a tab: YAML indents with spaces only)
name: tab
piles:
  - name: p
	shape: flat
