"""What every layer uses: input errors, settings, the spatial-vector orders,
signals, output folders, processes and progress lines. Imports nothing of the
package."""
