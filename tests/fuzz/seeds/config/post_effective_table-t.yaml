report: effective-table
reference: paper-table2
