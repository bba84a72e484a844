<robot name="a<b">
</robot>
